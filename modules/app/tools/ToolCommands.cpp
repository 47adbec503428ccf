// `splkit vision`, `splkit render`, `splkit gc decode` and `splkit ahp`.

#include <iostream>

#include <numbers>

#include "modules/app/CliChecks.h"
#include "modules/app/Command.h"
#include "modules/app/Paths.h"
#include "modules/app/tools/AhpTool.h"
#include "modules/app/tools/GcTool.h"
#include "modules/app/tools/ToolChecks.h"
#include "modules/app/tools/VisionTool.h"

namespace splkit {

namespace {

// The NAO's head joint limits (the pitch range narrows further with yaw: checked in the tools) and the
// torso tilt beyond which the robot is lying, not looking.
constexpr double kHeadYaw = 2.0857, kHeadPitchMin = -0.672, kHeadPitchMax = 0.5149;
constexpr double kTilt = std::numbers::pi / 2;

class VisionCommand : public Command {
 public:
  CLI::App* add(CLI::App& app) override {
    auto* c = app.add_subcommand(
        "vision",
        "Run the vision pipeline on one image (PNG/JPG, or raw YUYV with --size) and write its percepts; "
        "with --annotations, measure ball detection on a folder of images against COCO ball boxes");
    c->add_option("image", o_.image, "Image file (with --annotations: the folder the file names are in)")
        ->required();
    c->add_option("--camera", o_.camera, "top|bottom")->capture_default_str();
    c->add_option("--json", o_.json,
                  "Write the percepts (with --annotations: the figures) as JSON to this file");
    c->add_option("--annotations", o_.annotations,
                  "COCO file with ball boxes: evaluate the images of the folder against it")
        ->check(nonEmptyPath());
    c->add_option("--only", o_.only, "With --annotations: all, held_back or training (all but held_back)")
        ->capture_default_str()
        ->check(oneOf({"all", "held_back", "training"}));
    c->add_option("--model", o_.model, "The ball classifier (default: config/vision/ball_classifier.txt)");
    c->add_flag("--posed", o_.posed,
                "With --annotations: the whole pipeline with the camera posed by the flags, not the "
                "pose-free detector");
    c->add_option("--split", o_.split,
                  "The split file --only reads (default: config/vision/real_nao_split.yaml)")
        ->check(nonEmptyPath());
    c->add_option("--annotate-dir", o_.annotateDir,
                  "With --annotations: write each image with its boxes and detections (PNG) to this folder")
        ->check(nonEmptyPath());
    c->add_option("--annotate", o_.annotate, "Write the image with the percepts drawn (PNG)");
    c->add_option("--size", o_.size, "WxH of a raw YUYV image (e.g. 640x480)");
    c->add_option("--head-yaw", o_.headYaw, "rad")
        ->capture_default_str()
        ->check(finiteWithin(-kHeadYaw, kHeadYaw, "rad"));
    c->add_option("--head-pitch", o_.headPitch, "rad, positive looks down")
        ->capture_default_str()
        ->check(finiteWithin(kHeadPitchMin, kHeadPitchMax, "rad"));
    c->add_option("--torso-height", o_.torsoHeight, "m above the ground")
        ->capture_default_str()
        ->check(finiteWithin(0.05, 1.0, "m"));
    c->add_option("--torso-roll", o_.torsoRoll, "rad")
        ->capture_default_str()
        ->check(finiteWithin(-kTilt, kTilt, "rad"));
    c->add_option("--torso-pitch", o_.torsoPitch, "rad")
        ->capture_default_str()
        ->check(finiteWithin(-kTilt, kTilt, "rad"));
    c->add_option("--fov", o_.fov, "Horizontal,vertical field of view in degrees (default 60.9,47.6)")
        ->delimiter(',')
        ->expected(2)
        ->check(finiteWithin(10, 170, "degrees"));
    return c;
  }
  int run(const GlobalOptions& globals) override {
    // The split beside the other vision settings, unless given; only looked for when --only needs it.
    if (o_.model.empty())
      o_.model = (findConfigDir(globals.configDir) / "vision" / "ball_classifier.txt").string();
    if (!o_.annotations.empty() && o_.only != "all" && o_.split.empty()) {
      o_.split = (findConfigDir(globals.configDir) / "vision" / "real_nao_split.yaml").string();
    }
    return runVision(o_, std::cout, std::cerr);
  }

 private:
  VisionToolOptions o_;
};

class RenderCommand : public Command {
 public:
  CLI::App* add(CLI::App& app) override {
    auto* c = app.add_subcommand(
        "render", "Render one simulated camera image of a scene (PNG/JPG, or raw YUYV with a .yuv name)");
    c->add_option("out", o_.out, "Output file")->required();
    c->add_option("--camera", o_.camera, "top|bottom")->capture_default_str();
    c->add_option("--size", o_.size, "WxH")->capture_default_str();
    c->add_option("--robot", o_.robot, "x,y,heading of the robot whose camera it is")
        ->delimiter(',')
        ->expected(3)
        ->check(
            finiteWithin(-kFieldReach, kFieldReach));  // x and y in m; the heading is checked in runRender
    c->add_option("--ball", o_.ball, "x,y of the ball on the field")
        ->delimiter(',')
        ->expected(2)
        ->check(finiteWithin(-kFieldReach, kFieldReach, "m"));
    c->add_flag("--no-ball", noBall_, "No ball in the scene");
    c->add_option("--other", o_.others, "Another robot: x,y,heading,jersey colour (repeatable)");
    c->add_option("--head-yaw", o_.headYaw, "rad")
        ->capture_default_str()
        ->check(finiteWithin(-kHeadYaw, kHeadYaw, "rad"));
    c->add_option("--head-pitch", o_.headPitch, "rad")
        ->capture_default_str()
        ->check(finiteWithin(kHeadPitchMin, kHeadPitchMax, "rad"));
    c->add_option("--exposure", o_.exposure, "Gain on the light")
        ->capture_default_str()
        ->check(finiteWithin(0, 4));
    c->add_option("--colour-temperature", o_.colourTemperature, "K")
        ->capture_default_str()
        ->check(finiteWithin(2000, 12000, "K"));
    c->add_option("--noise", o_.noise, "Sensor noise sigma on Y")
        ->capture_default_str()
        ->check(finiteWithin(0, 64));
    c->add_option("--blur", o_.blur, "0..1")->capture_default_str()->check(finiteWithin(0, 1));
    c->add_option("--seed", o_.seed, "Noise seed")->capture_default_str()->check(unsignedWhole());
    return c;
  }
  int run(const GlobalOptions& globals) override {
    if (noBall_) o_.ball.clear();
    return runRender(o_, findConfigDir(globals.configDir).string(), std::cout, std::cerr);
  }

 private:
  RenderToolOptions o_;
  bool noBall_ = false;
};

class GcCommand : public Command {
 public:
  CLI::App* add(CLI::App& app) override {
    auto* gc = app.add_subcommand("gc", "GameController packets");
    gc->require_subcommand(1);
    auto* d = gc->add_subcommand(
        "decode",
        "Decode a GameController packet (118 bytes; a 32-byte return packet with --return) to JSON");
    d->add_option("file", file_, "Packet file, or - for standard input")->required();
    d->add_option("--league", league_, "League whose protocol the packet follows")->capture_default_str();
    // A version is one byte of the packet; decimal only (CLI11 alone would read "0x12" as 18).
    d->add_option("--version", version_, "RoboCupGameControlData version")
        ->capture_default_str()
        ->check(wholeWithin(0, 255));
    d->add_option("--return-version", returnVersion_, "RoboCupGameControlReturnData version")
        ->capture_default_str()
        ->check(wholeWithin(0, 255));
    d->add_flag("--return", isReturn_, "The file is a robot's return packet (RGrt)");
    return gc;
  }
  int run(const GlobalOptions&) override {
    return runGcDecode(file_, league_, version_, std::cout, std::cerr, isReturn_, returnVersion_);
  }

 private:
  std::string file_, league_ = "spl";
  int version_ = 18, returnVersion_ = 4;
  bool isReturn_ = false;
};

class AhpCommand : public Command {
 public:
  CLI::App* add(CLI::App& app) override {
    auto* c = app.add_subcommand(
        "ahp", "Work through one AHP decision (task nature, costs, winner) from a YAML file");
    c->add_option("file", file_, "YAML file: the task nature and the options' costs")->required();
    c->add_option("--json", json_, "Write the weights, CRs, fitness and winner as JSON to this file");
    return c;
  }
  int run(const GlobalOptions&) override { return runAhp(file_, json_, std::cout, std::cerr); }

 private:
  std::string file_, json_;
};

}  // namespace

std::unique_ptr<Command> visionCommand() {
  return std::make_unique<VisionCommand>();
}
std::unique_ptr<Command> renderCommand() {
  return std::make_unique<RenderCommand>();
}
std::unique_ptr<Command> gcCommand() {
  return std::make_unique<GcCommand>();
}
std::unique_ptr<Command> ahpCommand() {
  return std::make_unique<AhpCommand>();
}

}  // namespace splkit
