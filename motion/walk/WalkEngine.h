#pragma once

// An omnidirectional walk for the NAO, driven by a velocity request (vx, vy m/s, vtheta rad/s in the
// robot frame) and run once per body cycle (12 ms).
//
// Steps: each step one foot swings while the other carries the body. The swing foot's target is placed
// from the support foot by the step the request asks for; sideways and turning steps are taken by the
// leading foot only (the left foot when going left), the other foot closing up to the nominal stance, so
// the feet never cross or collide. Speed changes are ramped per step.
//
// The body: the walk frame (the torso's reference on the ground) moves from the midpoint of the feet at
// one step boundary to the midpoint at the next at constant speed; the centre of mass sways sideways as a
// linear inverted pendulum whose zero-moment point sits toward the support foot, whose periodic solution
// (cosh between the step boundaries) needs no preview and is continuous from step to step. The feet stay
// flat; the legs come from the analytic leg IK. Feedback: the filtered gyro moves the support ankle (pitch
// and roll) against the torso's rotation, and the support changes when the FSRs show that the swing foot
// carries the weight (not before a minimum, not after a maximum of the nominal step time).
//
// Odometry is the walk frame's planned motion, which is what the feet did if they did not slip.

#include <cstdint>
#include <string>

#include "motion/kinematics/BodyModel.h"
#include "motion/walk/InWalkKick.h"
#include "motion/walk/Pose2D.h"
#include "motion/walk/WalkParameters.h"

namespace splkit::motion {

// An in-walk kick (InWalkKick): the ball and where it should stop, robot frame at the cycle given (a
// changed ball re-anchors a kick that has not started its steps); foot 0 either, 1 left, 2 right. Each
// id is answered once: played, refused with the reason (a new id refuses a waiting one), or, when the
// request drops it before its steps, forgotten. The walk must be walking for it: one that stops refuses
// the kick still to come.
struct WalkKickRequest {
  bool active = false;
  std::uint32_t id = 0;
  Eigen::Vector2d ball = Eigen::Vector2d::Zero();
  Eigen::Vector2d target = Eigen::Vector2d::Zero();
  int foot = 0;
};

// The in-walk kicks since the engine was made: the last id answered, whether it is still to come or in
// its steps, and the last one's times.
struct WalkKickStatus {
  std::uint32_t id = 0;
  bool pending = false;  // waiting for the ball to come within reach, or in its two steps
  bool kicking = false;  // in the kick step
  int kicks = 0;
  double seconds = 0.0;         // the last kick step, start to landing
  double preStepSeconds = 0.0;  // and the pre-step before it
  bool clipped = false;         // the last kick needed a faster strike than max_foot_speed
  std::string refusal;          // why the last id was refused (empty: it was not)
};

struct WalkInput {
  Eigen::Vector3d request = Eigen::Vector3d::Zero();     // vx, vy m/s, vtheta rad/s; non-finite: zero
  bool walk = false;                                     // false: come to a stop and stand
  Eigen::Vector3d gyro = Eigen::Vector3d::Zero();        // rad/s, torso frame, bias removed
  Eigen::Vector2d torsoAngle = Eigen::Vector2d::Zero();  // rad: roll (> 0 leaning right), pitch (> 0 forward)
  double fsrLeft = 0.0;                                  // kg on each foot (sum of its FSRs)
  double fsrRight = 0.0;
  WalkKickRequest kick;
};

// Standing -> Starting (the weight moves onto the first support foot) -> Walking -> Stopping (speeds ramp
// to zero) -> Settling (a last half step without a swing, then the weight back on both feet) -> Standing.
enum class WalkState { Standing, Starting, Walking, Stopping, Settling };
const char* walkStateName(WalkState s);

struct WalkOutput {
  JointAngles q{};  // the legs and arms; the head and hands as given to reset()
  WalkState state = WalkState::Standing;
  bool leftSupport = true;
  double phase = 0.0;                               // time into the current step over its nominal duration
  int steps = 0;                                    // steps completed since reset
  Pose2D odometry;                                  // the walk frame since reset (planned; no slip)
  Eigen::Vector3d speed = Eigen::Vector3d::Zero();  // the ramped velocity of the current step
  bool reachable = true;                            // the leg IK reached both feet this cycle
  WalkKickStatus kick;
};

class WalkEngine {
 public:
  // `stand`: the joint angles the walk stands in and starts from (feet under the hips); the torso height
  // and the centre of mass position come from it. Throws std::invalid_argument for bad parameters.
  WalkEngine(const BodyModel& model, const WalkParameters& params, const JointAngles& stand,
             const InWalkKickParameters& kick = InWalkKickParameters());

  // Standing still at the walk's stand, with the head, arms and hands of `current`.
  void reset(const JointAngles& current);
  const WalkOutput& cycle(const WalkInput& in);
  const WalkOutput& output() const { return out_; }
  // The walk's own standing posture (what cycle() returns while standing).
  const JointAngles& standAngles() const { return standQ_; }
  bool standing() const { return out_.state == WalkState::Standing; }
  // Answers an in-walk kick id that cannot be made here (the caller's reason). A kick still to come is
  // superseded by it; one in its kick step plays out.
  void refuseKick(std::uint32_t id, const std::string& why);
  const WalkParameters& parameters() const { return p_; }
  // The request scaled onto the limits' ellipsoid (what the walk will actually try to walk).
  Eigen::Vector3d limit(const Eigen::Vector3d& request) const;

 private:
  struct StepPose;
  struct PendingKick {
    enum class Stage { Waiting, PreStep, KickStep };
    bool active = false;
    std::uint32_t id = 0;
    Eigen::Vector2d given = Eigen::Vector2d::Zero();  // the ball as given (robot frame)
    Eigen::Vector2d ball = Eigen::Vector2d::Zero(), target = Eigen::Vector2d::Zero();  // odometry frame
    Side foot = Side::Left;
    Stage stage = Stage::Waiting;
    double waited = 0.0;
    WalkKickPlan plan;
  };
  void takeKick(const WalkKickRequest& r);
  void dropKick(const std::string& why);  // refuses the kick to come, if any, and its step
  void answerRefused(std::uint32_t id, const std::string& why);  // the status only
  void planKickStep(const Pose2D& support, bool moving);
  bool planPreStep(const Pose2D& support);
  void finishKick();
  double latestStepEnd() const;  // s into the step by which it ends, landed or not
  void filterSensors(const WalkInput& in);
  bool advanceState(const WalkInput& in);
  void shiftWeight(const WalkInput& in);
  StepPose planStep() const;
  bool solveStep(const StepPose& pose);
  void balance(const StepPose& pose);
  void finishSettling();
  void endStepIfLanded(const WalkInput& in, const StepPose& pose);
  void startStep(bool walk, const Eigen::Vector3d& request);
  void solve(const Pose2D& leftFoot, double leftLift, const Pose2D& rightFoot, double rightLift,
             const Pose2D& torso, JointAngles& q, bool& reachable) const;
  double sway(double t) const;  // for the current step's duration and zero-moment point
  void absorbSpin(const Pose2D& support);

  BodyModel model_;
  WalkParameters p_;
  double torsoHeight_ = 0.0;
  double torsoBackX_ = 0.0;    // where the torso sits relative to the ankles' midpoint at the stand
  double pendulumTime_ = 0.0;  // sqrt(z / g)
  JointAngles standQ_{};
  JointAngles base_{};  // head, arms, hands

  // The plan, in the odometry frame.
  Pose2D left_, right_;  // feet (ankle projections) at the start of the step
  Pose2D swingStart_, swingTarget_;
  Pose2D walkStart_, walkTarget_;  // the walk frame at the step's start and end
  Pose2D carry_;                   // offset of the walk frame left over from an early or late switch
  double swayCarry_ = 0.0;
  bool swingLeft_ = true;
  double t_ = 0.0;         // s into the step
  double stepTime_ = 0.0;  // s, how long steps have been taking (low-passed)
  double heading_ = 0.0;   // rad, the torso's heading from the gyro, in the odometry frame
  double lastHeading_ = 0.0, lastPlanHeading_ = 0.0;
  double pendingPlanTurn_ = 0.0;  // the plan's turn in the last cycle, which the next gyro sample shows
  double desiredHeading_ = 0.0;   // where the requests' turn rates would have the robot face
  double stepStart_ = 0.0;        // s into the step at which it began (the first step begins half-way)
  Eigen::Vector3d speed_ = Eigen::Vector3d::Zero();
  Eigen::Vector2d gyro_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d tilt_ = Eigen::Vector2d::Zero();  // filtered torso roll, pitch
  bool stepEmpty_ = true;                           // this step moves nothing (stepping in place)
  // The current step's timing: the nominal one, or a kick step's.
  double stepT_ = 0.0;
  double stepZmp_ = 0.0;
  bool kickStep_ = false;
  Pose2D torso_;  // the torso's projection (the robot frame) last cycle, odometry frame
  InWalkKick inWalkKick_;
  PendingKick kick_;
  WalkKickStatus kickStatus_;
  WalkOutput out_;
};

}  // namespace splkit::motion
