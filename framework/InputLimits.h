#pragma once

// Every limit on what splkit reads, in one place (docs/limits.md is the table users see). A reader checks
// the size of its input against these before it parses, so a hostile or mistaken input (/dev/zero, a
// 25 MB YAML list, a PNG header claiming 100000x75000 pixels) is refused at once with the limit it broke,
// instead of running the machine out of memory. Each limit is far above any input splkit ships or the
// robot produces; the comment says what the real inputs measure.

#include <cstddef>
#include <cstdint>

namespace splkit::limits {

// YAML (configuration, scenarios, robot and field models, AHP problems). The largest shipped file,
// config/robots/nao_v6.yaml, is 15 KB; yaml-cpp needs about 230 bytes of memory per byte of a flat list,
// so 256 KiB keeps the worst accepted file near 60 MB and well under a second.
inline constexpr std::size_t kYamlFileBytes = 256 * 1024;
// Nodes after alias expansion ("billion laughs") and nesting depth; nao_v6.yaml has about 1500 nodes.
inline constexpr std::size_t kYamlNodes = 50'000;
inline constexpr int kYamlDepth = 64;

// Camera images read by `splkit vision` (PNG, JPEG or raw YUYV). The NAO v6 cameras give at most
// 1280x960; the sensor's full frame is 2592x1944. Checked from the file's header before decoding.
inline constexpr std::size_t kImageFileBytes = 64 * 1024 * 1024;
inline constexpr int kImageSide = 4096;
inline constexpr std::int64_t kImagePixels = 4096LL * 4096LL;

// AHP problems (`splkit ahp`): options are the robots that bid, criteria what a task weighs. SPL teams
// field at most 7 robots and SPEC.md weighs 3 criteria; the work grows with options^2 per criterion.
inline constexpr std::size_t kAhpOptions = 256;
inline constexpr std::size_t kAhpCriteria = 16;

// A GameController packet file (`splkit gc decode`): one datagram; the largest (RoboCupGameControlData
// v18) is under 300 bytes.
inline constexpr std::size_t kGcPacketFileBytes = 64 * 1024;

// COCO annotation files (`splkit vision DIR --annotations`, `splkit train-ball`). Whole data sets run to
// tens of MB (COCO 2017's val instances: 25 MB); real-nao's 34 images take 19 KB. The nesting bound is
// far above the format's own four levels and keeps a hostile "[[[[..." from exhausting the stack.
inline constexpr std::size_t kCocoFileBytes = 64 * 1024 * 1024;
inline constexpr int kCocoDepth = 32;

// A ball classifier file (config/vision/ball_classifier.txt, `--model`): three perceptrons of 6.8k
// weights each take 283 KB as text.
inline constexpr std::size_t kModelFileBytes = 4 * 1024 * 1024;

// One simulated run: a week of simulated time is far beyond any match (2 x 10 min halves).
inline constexpr double kSimSeconds = 7.0 * 24.0 * 3600.0;

// An earlier run's summary.json, read by `splkit sim --out DIR` to find the files that run wrote. The
// shipped scenarios' summaries are 10-200 KB; a whole game's event log stays under a few MB.
inline constexpr std::size_t kRunSummaryBytes = 64 * 1024 * 1024;

}  // namespace splkit::limits
