# Unit tests mirror the source tree (tests/unit/<folder>/<sub>/<Type>Test.cpp); integration tests run short
# lockstep scenarios. Every test binary is registered with CTest through gtest_discover_tests.
include(GoogleTest)

set(SPLKIT_TEST_ENV "SPLKIT_LOG_LEVEL=warn")

# Suites labelled single_threaded, which `make tsan` leaves out (ThreadSanitizer finds races between
# threads and lock-order inversions; these have neither, and they still run in the release and ASan
# builds). A suite is listed only when it tests a library without threads or locks (behaviour, motion,
# perception, teamcomm codecs and sockets, the simulator's single-threaded parts, the get-up and fall
# trials on one physics thread) and none of its tests starts a thread, as shown by
#   strace -f -qq -e trace=clone,clone3 bin/splkit_<library>_tests --gtest_filter='Suite.*' 2>&1 | grep -c CLONE_THREAD
# Framework suites stay under TSan even where single-threaded: the framework owns the locks. A suite
# whose test comes to start a thread (a worker, a Controller, a parallel Sim run) must leave this list.
set(SPLKIT_SINGLE_THREADED_SUITES
  # unit/behaviour
  Ahp AhpFastPath AllianceAgent BehaviourLayer Capability CbbaAgent CbbaRules GlobalGreedy Greedy HeadPolicy
  Hungarian HybridAllocator NearestGreedy Problem RoleAssigner SoccerRoles
  # unit/modules
  AhpTool FieldDescription Kernels KinematicModel KinematicRobot MassMatrix MinimalBody PlotTest PlotTicks
  Referee RobotDescription RobotMotions SimBody SimRobot SimSolver SimWorld TruthPerception
  # unit/motion
  ArmKinematics BodyModel FallDetector ForwardKinematics HeadEngine HeadKinematics HeadScan KeyframeMotion
  LegKinematics PoseInterpolator WalkEngine
  # unit/perception
  BallDetectorRendered BallDetectorSynthetic BallTrackerRendered CameraModelTest FieldColourEstimate
  FieldFeatureDetector RobotDetectorRendered VisionPipelineTest YuyvTest
  LowVarianceResampleTest NisMonitorTest OdometryMotionModelTest ParticleFilterTest PoseKalmanFilterTest
  FieldLandmarks LocalisationObservations MeasurementModels MeasurementLinearise PoseCandidates FieldSymmetry
  BallFilter TeamBall ObstacleModel Localiser
  # unit/teamcomm
  BitStream BudgetGovernor GameControllerCodec GameControllerReceiver GameControllerReturnData Ipv4
  SimNetwork TeamChannel TeamChannelOverUdp TeamMessage TeamReceiver UdpNetwork UdpSocket LatchedNetwork
  # unit/modules/nao
  LolaActuatorMap LolaCodec LolaJointCommand LolaScan LolaSensorMap SafeState StepReport V4l2Camera FileCamera
  CameraStreamWire
  # integration
  FallDetection GetUp LyingStart)
list(TRANSFORM SPLKIT_SINGLE_THREADED_SUITES APPEND ".*" OUTPUT_VARIABLE SPLKIT_SINGLE_THREADED_FILTER)
list(JOIN SPLKIT_SINGLE_THREADED_FILTER ":" SPLKIT_SINGLE_THREADED_FILTER)

# One test binary per library, from the folder that mirrors it, linking only that library (and what it
# links): a motion test links neither Bullet nor OpenCV, and a change to one library rebuilds its tests
# and those of the libraries above it, no others. `folders` may list several (a CMake list).
function(splkit_test_binary name folders)
  set(sources)
  foreach(folder IN LISTS folders)
    file(GLOB_RECURSE found CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*Test.cpp)
    list(APPEND sources ${found})
  endforeach()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  # Real NAO images (../shared/data/real-nao) are read where present, never copied here (licences).
  target_compile_definitions(${name} PRIVATE SPLKIT_CONFIG_DIR="${SPLKIT_ROOT}/config"
    SPLKIT_REAL_NAO_DIR="${SPLKIT_ROOT}/../shared/data/real-nao" SPLKIT_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "-${SPLKIT_SINGLE_THREADED_FILTER}"
    PROPERTIES ENVIRONMENT "${SPLKIT_TEST_ENV}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "${SPLKIT_SINGLE_THREADED_FILTER}"
    PROPERTIES ENVIRONMENT "${SPLKIT_TEST_ENV}" LABELS single_threaded)
endfunction()

splkit_test_binary(splkit_framework_tests unit/framework splkit_framework)
splkit_test_binary(splkit_motion_tests unit/motion splkit_motion)
splkit_test_binary(splkit_teamcomm_tests unit/teamcomm splkit_teamcomm)
splkit_test_binary(splkit_behaviour_tests unit/behaviour splkit_behaviour)
# Vision's tests render their scenes (the renderer needs no physics: splkit_sim_render has no Bullet), and
# read the real NAO images of ../shared/data/real-nao with imgcodecs.
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
splkit_test_binary(splkit_perception_tests unit/perception splkit_perception splkit_sim_render opencv_imgcodecs)
splkit_test_binary(splkit_modules_tests
  "unit/modules/assembly;unit/modules/body;unit/modules/motion;unit/modules/perception;unit/modules/robot"
  splkit_modules)
# FileCamera's tests decode real NAO images with imgcodecs, which the robot program leaves out.
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
splkit_test_binary(splkit_nao_tests "unit/modules/nao;unit/modules/robotprogram" splkit_robot_program
  opencv_imgcodecs)
splkit_test_binary(splkit_sim_tests unit/modules/sim splkit_sim)
splkit_test_binary(splkit_app_tests unit/modules/app splkit_app)
splkit_test_binary(splkit_integration_tests integration splkit_app)

# tests/lola: the simulator serving LoLA to robot processes (lola/README.md).
add_subdirectory(lola)

# tests/bundle: the NAO V6 bundle from an empty folder, and the deploy script's dry run (bundle/README.md).
add_subdirectory(bundle)

# tests/bad_input: generated bad inputs of every class replayed against the program (bad_input/README.md).
# Labelled bad_input: `make check` runs them under ASan+UBSan (a sample) but not under TSan.
file(GLOB SPLKIT_BAD_INPUT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bad_input/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/bad_input/cases/*.cpp)
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
add_executable(splkit_bad_input_tests ${SPLKIT_BAD_INPUT_SOURCES})
target_include_directories(splkit_bad_input_tests PRIVATE ${SPLKIT_ROOT})
target_link_libraries(splkit_bad_input_tests PRIVATE GTest::gtest GTest::gtest_main ${OpenCV_LIBS})
target_compile_definitions(splkit_bad_input_tests PRIVATE SPLKIT_EXE="$<TARGET_FILE:splkit>"
  SPLKIT_CONFIG_DIR="${SPLKIT_ROOT}/config" SPLKIT_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
add_dependencies(splkit_bad_input_tests splkit)
# One CTest test per class (a group of cases in one process), not per case: the test binary's own start
# (OpenCV's libraries, the cases generated) would cost as much as the case.
set(SPLKIT_BAD_INPUT_GROUPS files numbers_sim numbers_vision numbers_render "numbers_gc:numbers_bench" cli
  scenario model ahp gc image output control)
foreach(group IN LISTS SPLKIT_BAD_INPUT_GROUPS)
  string(REPLACE ":" "_and_" name "${group}")
  string(REPLACE ":" "_*:Generated/BadInputTest.IsHandled/" filter "${group}")
  add_test(NAME bad_input.${name} COMMAND splkit_bad_input_tests --gtest_brief=1
    "--gtest_filter=Generated/BadInputTest.IsHandled/${filter}_*")
  set_tests_properties(bad_input.${name} PROPERTIES ENVIRONMENT "${SPLKIT_TEST_ENV}" LABELS bad_input)
endforeach()
add_test(NAME bad_input.cases COMMAND splkit_bad_input_tests --gtest_brief=1 "--gtest_filter=BadInputCases.*")
set_tests_properties(bad_input.cases PROPERTIES ENVIRONMENT "${SPLKIT_TEST_ENV}" LABELS bad_input)

# The program itself: errors at the command line are part of its contract.
add_test(NAME cli.help COMMAND splkit --help)
add_test(NAME cli.version COMMAND splkit --version)
set_tests_properties(cli.version PROPERTIES PASS_REGULAR_EXPRESSION "splkit [0-9]+\\.[0-9]+\\.[0-9]+")
add_test(NAME cli.scenarios COMMAND splkit --config ${SPLKIT_ROOT}/config scenarios)
set_tests_properties(cli.scenarios PROPERTIES PASS_REGULAR_EXPRESSION "failures .*\nlineup .*\nstand .*\nwalk .*\nwatchdog ")
add_test(NAME cli.sim_missing_file COMMAND splkit --config ${SPLKIT_ROOT}/config sim --scenario /nonexistent/x.yaml)
set_tests_properties(cli.sim_missing_file PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli.sim_missing_file_message COMMAND splkit --config ${SPLKIT_ROOT}/config sim --scenario /nonexistent/x.yaml)
set_tests_properties(cli.sim_missing_file_message PROPERTIES PASS_REGULAR_EXPRESSION "/nonexistent/x.yaml")
add_test(NAME cli.bad_subcommand COMMAND splkit frobnicate)
set_tests_properties(cli.bad_subcommand PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli.bench_memory_quick COMMAND splkit bench memory --quick --json ${CMAKE_CURRENT_BINARY_DIR}/bench_memory.json)
set_tests_properties(cli.bench_memory_quick PROPERTIES PASS_REGULAR_EXPRESSION "read ns")
set_tests_properties(cli.help cli.version cli.scenarios cli.sim_missing_file cli.sim_missing_file_message
  cli.bad_subcommand cli.bench_memory_quick PROPERTIES ENVIRONMENT "${SPLKIT_TEST_ENV}")

add_test(NAME cli.sim_malformed_yaml COMMAND splkit --config ${SPLKIT_ROOT}/config sim --scenario ${CMAKE_CURRENT_SOURCE_DIR}/data/malformed.yaml)
set_tests_properties(cli.sim_malformed_yaml PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli.sim_malformed_yaml_message COMMAND splkit --config ${SPLKIT_ROOT}/config sim --scenario ${CMAKE_CURRENT_SOURCE_DIR}/data/malformed.yaml)
set_tests_properties(cli.sim_malformed_yaml_message PROPERTIES PASS_REGULAR_EXPRESSION "malformed.yaml:[0-9]+:[0-9]+: ")
add_test(NAME cli.sim_writes_summary COMMAND splkit --config ${SPLKIT_ROOT}/config sim --scenario stand --duration 1 --quiet --out ${CMAKE_CURRENT_BINARY_DIR}/sim-out)
set_tests_properties(cli.sim_writes_summary PROPERTIES PASS_REGULAR_EXPRESSION "wrote .*summary.json")
add_test(NAME cli.sim_bad_duration COMMAND splkit --config ${SPLKIT_ROOT}/config sim --duration -3)
set_tests_properties(cli.sim_bad_duration PROPERTIES WILL_FAIL TRUE)
set_tests_properties(cli.sim_malformed_yaml cli.sim_malformed_yaml_message cli.sim_writes_summary cli.sim_bad_duration
  PROPERTIES ENVIRONMENT "${SPLKIT_TEST_ENV}")
add_test(NAME cli.sim_kinematic_override COMMAND splkit --config ${SPLKIT_ROOT}/config sim --scenario stand --fidelity kinematic --duration 1 --quiet)
set_tests_properties(cli.sim_kinematic_override PROPERTIES PASS_REGULAR_EXPRESSION "kinematic" ENVIRONMENT "${SPLKIT_TEST_ENV}")
add_test(NAME cli.sim_realtime COMMAND splkit --config ${SPLKIT_ROOT}/config sim --scenario walk --duration 0.5 --realtime --quiet)
set_tests_properties(cli.sim_realtime PROPERTIES PASS_REGULAR_EXPRESSION "0.5 s simulated" ENVIRONMENT "${SPLKIT_TEST_ENV}")
add_test(NAME cli.sim_bad_fidelity COMMAND splkit --config ${SPLKIT_ROOT}/config sim --fidelity fast)
set_tests_properties(cli.sim_bad_fidelity PROPERTIES WILL_FAIL TRUE ENVIRONMENT "${SPLKIT_TEST_ENV}")
add_test(NAME cli.sim_camera COMMAND splkit --config ${SPLKIT_ROOT}/config sim --scenario vision --perception camera --duration 1 --quiet)
set_tests_properties(cli.sim_camera PROPERTIES PASS_REGULAR_EXPRESSION "1.0 s simulated" ENVIRONMENT "${SPLKIT_TEST_ENV}")
add_test(NAME cli.sim_bad_perception COMMAND splkit --config ${SPLKIT_ROOT}/config sim --perception eyes)
set_tests_properties(cli.sim_bad_perception PROPERTIES WILL_FAIL TRUE ENVIRONMENT "${SPLKIT_TEST_ENV}")
add_test(NAME cli.bench_sim_quick COMMAND splkit --config ${SPLKIT_ROOT}/config bench sim --quick)
set_tests_properties(cli.bench_sim_quick PROPERTIES PASS_REGULAR_EXPRESSION "ball_roll_error_pct.*rtf_kinematic_14" ENVIRONMENT "${SPLKIT_TEST_ENV}")

# splkit gc decode: a captured GameController packet as JSON; a malformed one is an error saying what is wrong.
set(SPLKIT_GC_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
add_test(NAME cli.gc_decode COMMAND splkit gc decode ${SPLKIT_GC_DATA}/gc_v18_playing.bin)
set_tests_properties(cli.gc_decode PROPERTIES PASS_REGULAR_EXPRESSION "\"secsRemaining\": 312,")
add_test(NAME cli.gc_decode_exit_status COMMAND splkit gc decode ${SPLKIT_GC_DATA}/gc_v18_playing.bin)
add_test(NAME cli.gc_decode_stdin
  COMMAND sh -c "\"$<TARGET_FILE:splkit>\" gc decode - < \"${SPLKIT_GC_DATA}/gc_v18_playing.bin\"")
set_tests_properties(cli.gc_decode_stdin PROPERTIES PASS_REGULAR_EXPRESSION "\"stateName\": \"PLAYING\"")
add_test(NAME cli.gc_decode_short COMMAND splkit gc decode ${SPLKIT_GC_DATA}/gc_short.bin)
set_tests_properties(cli.gc_decode_short PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli.gc_decode_short_message COMMAND splkit gc decode ${SPLKIT_GC_DATA}/gc_short.bin)
set_tests_properties(cli.gc_decode_short_message PROPERTIES
  PASS_REGULAR_EXPRESSION "splkit gc decode .*gc_short.bin: length 117 bytes, expected 118")
add_test(NAME cli.gc_decode_return COMMAND splkit gc decode --return ${SPLKIT_GC_DATA}/gc_return_v4.bin)
set_tests_properties(cli.gc_decode_return PROPERTIES PASS_REGULAR_EXPRESSION "\"playerNum\": 3,.*\"ballAge\": 2.5,")
add_test(NAME cli.gc_decode_missing_file COMMAND splkit gc decode /nonexistent/gc.bin)
set_tests_properties(cli.gc_decode_missing_file PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli.gc_decode_missing_file_message COMMAND splkit gc decode /nonexistent/gc.bin)
set_tests_properties(cli.gc_decode_missing_file_message PROPERTIES
  PASS_REGULAR_EXPRESSION "/nonexistent/gc.bin: no such file")
add_test(NAME cli.gc_decode_other_version COMMAND splkit gc decode --version 17 ${SPLKIT_GC_DATA}/gc_v18_playing.bin)
set_tests_properties(cli.gc_decode_other_version PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli.gc_decode_other_league_message
  COMMAND splkit gc decode --league hsl ${SPLKIT_GC_DATA}/gc_v18_playing.bin)
set_tests_properties(cli.gc_decode_other_league_message PROPERTIES
  PASS_REGULAR_EXPRESSION "league 'hsl' is not supported.*2026 Humanoid Soccer League")
set_tests_properties(cli.gc_decode cli.gc_decode_exit_status cli.gc_decode_stdin cli.gc_decode_short
  cli.gc_decode_short_message cli.gc_decode_return cli.gc_decode_missing_file cli.gc_decode_missing_file_message
  cli.gc_decode_other_version cli.gc_decode_other_league_message PROPERTIES ENVIRONMENT "${SPLKIT_TEST_ENV}")
add_test(NAME cli.bench_teamcomm_quick COMMAND splkit --config ${SPLKIT_ROOT}/config bench teamcomm --quick --json ${CMAKE_CURRENT_BINARY_DIR}/bench_teamcomm.json)
set_tests_properties(cli.bench_teamcomm_quick PROPERTIES PASS_REGULAR_EXPRESSION "max_message_bytes [0-9]+ .*packets_per_team_per_game [0-9]+" ENVIRONMENT "${SPLKIT_TEST_ENV}")

# splkit ahp: SPEC.md 7.1's worked example picks robot C; an inconsistent task nature is refused.
add_test(NAME cli.ahp_worked_example COMMAND splkit ahp ${SPLKIT_ROOT}/config/ahp/worked_example.yaml
  --json ${CMAKE_CURRENT_BINARY_DIR}/ahp_worked_example.json)
set_tests_properties(cli.ahp_worked_example PROPERTIES
  PASS_REGULAR_EXPRESSION "criteria weights: time 0.7482, energy 0.1804, distance 0.0714.*winner: C \\(fitness 0.599")
add_test(NAME cli.ahp_energy_first COMMAND splkit ahp ${SPLKIT_ROOT}/config/ahp/energy_first.yaml)
set_tests_properties(cli.ahp_energy_first PROPERTIES PASS_REGULAR_EXPRESSION "winner: B ")
# A cycle (time over energy over distance over time), written at configure time so no broken example
# sits in config/.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/ahp_inconsistent.yaml
  "criteria: [time, energy, distance]\n"
  "criteria_matrix: [[1, 5, 1/5], [1/5, 1, 5], [5, 1/5, 1]]\n"
  "options: [A, B]\n"
  "costs: {A: [1, 2, 3], B: [2, 1, 3]}\n")
add_test(NAME cli.ahp_inconsistent COMMAND splkit ahp ${CMAKE_CURRENT_BINARY_DIR}/ahp_inconsistent.yaml)
set_tests_properties(cli.ahp_inconsistent PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli.ahp_inconsistent_message COMMAND splkit ahp ${CMAKE_CURRENT_BINARY_DIR}/ahp_inconsistent.yaml)
set_tests_properties(cli.ahp_inconsistent_message PROPERTIES
  PASS_REGULAR_EXPRESSION "ahp_inconsistent.yaml:[0-9]+:[0-9]+: .*criteria matrix is inconsistent: CR = [0-9.]+ > 0.1")
set_tests_properties(cli.ahp_worked_example cli.ahp_energy_first cli.ahp_inconsistent cli.ahp_inconsistent_message
  PROPERTIES ENVIRONMENT "${SPLKIT_TEST_ENV}")

# The task allocator: bench allocation's quick run prints the comparison table; a reach-the-goal run
# writes its plots beside the summary.
add_test(NAME cli.bench_allocation_quick COMMAND splkit bench allocation --quick --json ${CMAKE_CURRENT_BINARY_DIR}/bench_allocation.json)
# The allocation bench runs the allocators on one thread (no thread started; see SPLKIT_SINGLE_THREADED_SUITES).
set_tests_properties(cli.bench_allocation_quick PROPERTIES PASS_REGULAR_EXPRESSION "hybrid .*cbba .*hybrid_exact"
  ENVIRONMENT "${SPLKIT_TEST_ENV}" LABELS single_threaded)
add_test(NAME cli.bench_walk_quick COMMAND splkit --config ${SPLKIT_ROOT}/config bench walk --quick --json ${CMAKE_CURRENT_BINARY_DIR}/bench_walk.json)
set_tests_properties(cli.bench_walk_quick PROPERTIES
  PASS_REGULAR_EXPRESSION "ik_roundtrip_max_error_m .*walk_cycle_us .*max_forward_mps .*max_sideways_mps .*max_turn_dps .*falls_per_10min .*odometry_drift_pct .*get up from the back"
  ENVIRONMENT "${SPLKIT_TEST_ENV}" LABELS long)
# bench kick (quick: 12 kicks, a few seconds): every series and the chart, beside the JSON.
add_test(NAME cli.bench_kick_quick COMMAND splkit --config ${SPLKIT_ROOT}/config bench kick --quick --json ${CMAKE_CURRENT_BINARY_DIR}/bench_kick.json)
set_tests_properties(cli.bench_kick_quick PROPERTIES
  PASS_REGULAR_EXPRESSION "d1 +asked 1.0 m: reached [0-9].*d3 .*left45 .*right90 .*direction_rms_deg .*falls .*kick_s .*wrote .*kick_accuracy.png"
  ENVIRONMENT "${SPLKIT_TEST_ENV}")
# bench localisation (quick: every phase short, about a minute): every figure printed, in both modes.
add_test(NAME cli.bench_localisation_quick COMMAND splkit --config ${SPLKIT_ROOT}/config bench localisation --quick --json ${CMAKE_CURRENT_BINARY_DIR}/bench_localisation.json)
set_tests_properties(cli.bench_localisation_quick PROPERTIES
  PASS_REGULAR_EXPRESSION "route \\(camera.*pose_rmse_m .*kidnaps \\(camera.*symmetry \\(camera.*route \\(truth.*symmetry \\(truth.*update_us .*particles median [0-9]"
  ENVIRONMENT "${SPLKIT_TEST_ENV}" LABELS long)
# The shipped ball classifier is what `splkit train-ball` makes from the real images and the renderer
# (docs/vision-real.md): retrained here and compared byte for byte, model and record. Skipped (77) without
# ../shared/data/real-nao.
add_test(NAME vision.ball_model_reproducible COMMAND sh -c "test -f \"${SPLKIT_ROOT}/../shared/data/real-nao/annotations.json\" || exit 77; \"$<TARGET_FILE:splkit>\" --config \"${SPLKIT_ROOT}/config\" train-ball --out \"${CMAKE_CURRENT_BINARY_DIR}/ball_classifier.txt\" --record \"${CMAKE_CURRENT_BINARY_DIR}/ball_classifier_record.yaml\" && cmp \"${CMAKE_CURRENT_BINARY_DIR}/ball_classifier.txt\" \"${SPLKIT_ROOT}/config/vision/ball_classifier.txt\" && cmp \"${CMAKE_CURRENT_BINARY_DIR}/ball_classifier_record.yaml\" \"${SPLKIT_ROOT}/config/vision/ball_classifier_record.yaml\"")
set_tests_properties(vision.ball_model_reproducible PROPERTIES SKIP_RETURN_CODE 77 ENVIRONMENT "${SPLKIT_TEST_ENV}" LABELS long)
add_test(NAME cli.sim_reach_goal_pictures COMMAND sh -c "\"$<TARGET_FILE:splkit>\" --config \"${SPLKIT_ROOT}/config\" sim --scenario reach_goal --quiet --out \"${CMAKE_CURRENT_BINARY_DIR}/reach-goal\" && test -s \"${CMAKE_CURRENT_BINARY_DIR}/reach-goal/allocation_progress.png\"")
set_tests_properties(cli.sim_reach_goal_pictures PROPERTIES ENVIRONMENT "${SPLKIT_TEST_ENV}")

# Vision: `splkit render` draws a frame of a known scene, `splkit vision` finds the ball in it (1.5 m ahead,
# 0.2 m left of the robot at -2,0) from the PNG and from raw YUYV; bad images and poses are errors that
# say what is wrong.
set(SPLKIT_VISION_DIR ${CMAKE_CURRENT_BINARY_DIR}/vision)
file(MAKE_DIRECTORY ${SPLKIT_VISION_DIR})
add_test(NAME cli.render_frame COMMAND splkit --config ${SPLKIT_ROOT}/config render ${SPLKIT_VISION_DIR}/frame.png --robot -2,0,0 --ball -0.5,0.2 --other 0.5,-0.6,3.1,red)
add_test(NAME cli.render_frame_yuyv COMMAND splkit --config ${SPLKIT_ROOT}/config render ${SPLKIT_VISION_DIR}/frame.yuv --robot -2,0,0 --ball -0.5,0.2)
set_tests_properties(cli.render_frame cli.render_frame_yuyv PROPERTIES FIXTURES_SETUP vision_frames PASS_REGULAR_EXPRESSION "wrote ")
add_test(NAME cli.vision_png COMMAND splkit vision ${SPLKIT_VISION_DIR}/frame.png --json ${SPLKIT_VISION_DIR}/frame.json --annotate ${SPLKIT_VISION_DIR}/frame_annotated.png)
add_test(NAME cli.vision_yuyv COMMAND splkit vision ${SPLKIT_VISION_DIR}/frame.yuv --size 640x480)
set_tests_properties(cli.vision_png cli.vision_yuyv PROPERTIES FIXTURES_REQUIRED vision_frames
  PASS_REGULAR_EXPRESSION ": 1 balls, .*ball at .*: 1\\.[45][0-9]* m ahead, 0\\.[12][0-9]* m left")
add_test(NAME cli.vision_writes_files COMMAND sh -c "\"$<TARGET_FILE:splkit>\" vision \"${SPLKIT_VISION_DIR}/frame.png\" --json \"${SPLKIT_VISION_DIR}/w.json\" --annotate \"${SPLKIT_VISION_DIR}/w.png\" && grep -q radius_px \"${SPLKIT_VISION_DIR}/w.json\" && test -s \"${SPLKIT_VISION_DIR}/w.png\"")
set_tests_properties(cli.vision_writes_files PROPERTIES FIXTURES_REQUIRED vision_frames)
add_test(NAME cli.vision_yuyv_wrong_size COMMAND splkit vision ${SPLKIT_VISION_DIR}/frame.yuv --size 320x240)
set_tests_properties(cli.vision_yuyv_wrong_size PROPERTIES FIXTURES_REQUIRED vision_frames
  PASS_REGULAR_EXPRESSION "614400 bytes, but YUYV at 320x240 needs 153600")
add_test(NAME cli.vision_grey COMMAND splkit vision ${SPLKIT_GC_DATA}/grey_640x480.png)
set_tests_properties(cli.vision_grey PROPERTIES PASS_REGULAR_EXPRESSION "grey_640x480.png: a one-channel")
add_test(NAME cli.vision_odd_size COMMAND splkit vision ${SPLKIT_GC_DATA}/odd_641x481.png)
set_tests_properties(cli.vision_odd_size PROPERTIES PASS_REGULAR_EXPRESSION "width 641 is odd")
add_test(NAME cli.vision_not_4_3 COMMAND splkit vision ${SPLKIT_GC_DATA}/wide_640x360.png)
set_tests_properties(cli.vision_not_4_3 PROPERTIES PASS_REGULAR_EXPRESSION "640x360 is not 4:3")
add_test(NAME cli.vision_not_an_image COMMAND splkit vision ${SPLKIT_GC_DATA}/not_an_image.png)
set_tests_properties(cli.vision_not_an_image PROPERTIES PASS_REGULAR_EXPRESSION "not_an_image.png: not a PNG or JPEG file")
add_test(NAME cli.vision_missing COMMAND splkit vision /nonexistent/frame.png)
set_tests_properties(cli.vision_missing PROPERTIES PASS_REGULAR_EXPRESSION "/nonexistent/frame.png: no such file")
add_test(NAME cli.vision_bad_pose COMMAND splkit vision ${SPLKIT_VISION_DIR}/frame.png --head-pitch 1.2)
set_tests_properties(cli.vision_bad_pose PROPERTIES FIXTURES_REQUIRED vision_frames
  PASS_REGULAR_EXPRESSION "--head-pitch: 1.2 is out of range -0.672..0.5149 rad")
add_test(NAME cli.vision_bad_height COMMAND splkit vision ${SPLKIT_VISION_DIR}/frame.png --torso-height 3)
set_tests_properties(cli.vision_bad_height PROPERTIES FIXTURES_REQUIRED vision_frames PASS_REGULAR_EXPRESSION "--torso-height: 3 is out of range 0.05..1 m")
# A ball classifier that is not one, or not there: the single-image path loads it as the robot would.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/not_a_model.txt "hello\n")
add_test(NAME cli.vision_bad_model COMMAND splkit vision ${SPLKIT_VISION_DIR}/frame.png --model ${CMAKE_CURRENT_BINARY_DIR}/not_a_model.txt)
set_tests_properties(cli.vision_bad_model PROPERTIES FIXTURES_REQUIRED vision_frames
  PASS_REGULAR_EXPRESSION "not_a_model.txt:1: not a ball classifier")
add_test(NAME cli.vision_missing_model COMMAND splkit vision ${SPLKIT_VISION_DIR}/frame.png --model /nonexistent/model.txt)
set_tests_properties(cli.vision_missing_model PROPERTIES FIXTURES_REQUIRED vision_frames
  PASS_REGULAR_EXPRESSION "/nonexistent/model.txt: no such file")
set_tests_properties(cli.render_frame cli.render_frame_yuyv cli.vision_png cli.vision_yuyv cli.vision_writes_files
  cli.vision_yuyv_wrong_size cli.vision_grey cli.vision_odd_size cli.vision_not_4_3 cli.vision_not_an_image
  cli.vision_missing cli.vision_bad_pose cli.vision_bad_height cli.vision_bad_model cli.vision_missing_model
  PROPERTIES ENVIRONMENT "${SPLKIT_TEST_ENV}")
# The error cases exit non-zero as well.
foreach(t grey_640x480 odd_641x481 wide_640x360 not_an_image)
  add_test(NAME cli.vision_fails_${t} COMMAND splkit vision ${SPLKIT_GC_DATA}/${t}.png)
  set_tests_properties(cli.vision_fails_${t} PROPERTIES WILL_FAIL TRUE ENVIRONMENT "${SPLKIT_TEST_ENV}")
endforeach()
add_test(NAME cli.bench_vision_quick COMMAND splkit --config ${SPLKIT_ROOT}/config bench vision --quick --json ${CMAKE_CURRENT_BINARY_DIR}/bench_vision.json)
set_tests_properties(cli.bench_vision_quick PROPERTIES
  PASS_REGULAR_EXPRESSION "nominal .*noisiest .*darkest .*320x240: render"
  ENVIRONMENT "${SPLKIT_TEST_ENV}" LABELS long)
