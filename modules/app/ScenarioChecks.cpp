#include "modules/app/ScenarioChecks.h"

#include "framework/Logging.h"

#include <cmath>
#include <cstdio>
#include <string_view>

#include "modules/app/Scenario.h"

namespace splkit {

namespace {

// The byte offset of the first byte that breaks UTF-8 (RFC 3629: no overlong forms, no surrogates,
// nothing past U+10FFFF), or npos if the text is valid.
std::size_t invalidUtf8At(std::string_view s) {
  std::size_t i = 0;
  while (i < s.size()) {
    const auto c = static_cast<unsigned char>(s[i]);
    std::size_t n = 0;
    unsigned lo = 0x80, hi = 0xBF;  // the range of the second byte
    if (c < 0x80) {
      ++i;
      continue;
    } else if (c >= 0xC2 && c <= 0xDF) {
      n = 1;
    } else if (c >= 0xE0 && c <= 0xEF) {
      n = 2;
      if (c == 0xE0) lo = 0xA0;
      if (c == 0xED) hi = 0x9F;
    } else if (c >= 0xF0 && c <= 0xF4) {
      n = 3;
      if (c == 0xF0) lo = 0x90;
      if (c == 0xF4) hi = 0x8F;
    } else {
      return i;
    }
    if (i + n >= s.size()) return i;  // cut short
    for (std::size_t k = 1; k <= n; ++k) {
      const auto b = static_cast<unsigned char>(s[i + k]);
      if (b < (k == 1 ? lo : 0x80) || b > (k == 1 ? hi : 0xBF)) return i;
    }
    i += n + 1;
  }
  return std::string_view::npos;
}

std::string utf8Error(std::size_t at) {
  return "not valid UTF-8 (byte " + std::to_string(at + 1) + "; a scenario's text is UTF-8)";
}

std::string readableNumber(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", v);
  return buffer;
}

std::string readablePoint(const Eigen::Vector2d& p) {
  return "(" + readableNumber(p.x()) + ", " + readableNumber(p.y()) + ")";
}

// A place written at `where` must be on the carpet: the field and its border.
void checkOnCarpet(const ConfigNode& where, const Eigen::Vector2d& p, const FieldDescription& field,
                   const char* what) {
  const double halfX = field.length / 2 + field.border, halfY = field.width / 2 + field.border;
  if (std::abs(p.x()) <= halfX && std::abs(p.y()) <= halfY) return;
  where.fail(std::string(what) + " " + readablePoint(p) + " is off the carpet (x within ±" +
             readableNumber(halfX) + ", y within ±" + readableNumber(halfY) + ": the " + field.name +
             " field and its " + readableNumber(field.border) + " m border)");
}

void checkClearOfPosts(const ConfigNode& where, const Eigen::Vector2d& p, const FieldDescription& field,
                       const char* what) {
  const double clearance = kRobotRadius + field.goal.postDiameter / 2;
  for (const Eigen::Vector2d& post : field.goalPosts()) {
    if ((p - post).norm() < clearance)
      where.fail(std::string(what) + " " + readablePoint(p) + " overlaps the goal post at " +
                 readablePoint(post) + " (a robot's centre stays " + readableNumber(clearance) +
                 " m from a post's centre)");
  }
}

// `pose` (written at `where`) is one of the robot model's: the poses MotionEngine can take.
void checkKnownPose(const ConfigNode& where, const std::string& pose, const std::string& who,
                    const RobotDescription& robot) {
  if (robot.poses.count(pose)) return;
  std::string known;
  for (const auto& [name, angles] : robot.poses)
    known += (known.empty() ? "" : ", ") + name;
  where.fail(who + "unknown pose '" + pose + "' (" + robot.name + " knows: " + known + ")");
}

// A kidnap target closer than kMinRobotDistance to another robot's start. This compares with where the
// others started, not where they are at the kidnap's time (robots move): it catches the copy-paste
// mistake of a target equal to a start, not every collision.
void checkKidnap(const Scenario& s, const ScenarioEvent& e, const ConfigNode& where) {
  const Eigen::Vector2d target = e.values.head<2>();
  for (std::size_t k = 0; k < s.robots.size(); ++k) {
    if (static_cast<int>(k) == e.robot) continue;
    if ((s.robots[k].at.head<2>() - target).norm() < kMinRobotDistance)
      where.fail("kidnap target " + readablePoint(target) + " is closer than " +
                 readableNumber(kMinRobotDistance) + " m to robot " + std::to_string(k + 1) +
                 "'s starting position " + readablePoint(s.robots[k].at.head<2>()));
  }
}

}  // namespace

void checkUtf8(const ConfigNode& node) {
  if (node.isScalar()) {
    if (const auto at = invalidUtf8At(node.scalar()); at != std::string_view::npos) node.fail(utf8Error(at));
    return;
  }
  if (node.isMap()) {
    for (const auto& key : node.keys()) {
      const ConfigNode child = node[key];
      if (const auto at = invalidUtf8At(key); at != std::string_view::npos)
        throw ConfigError(child.keyLocation(), "a key is " + utf8Error(at));
      checkUtf8(child);
    }
  } else if (node.isSequence()) {
    for (const auto& child : node.elements())
      checkUtf8(child);
  }
}

void checkModulesSection(const ConfigNode& modules, const std::vector<std::string>& known) {
  if (!modules.isDefined() || modules.isNull()) return;
  if (!modules.isMap()) modules.failExpected("a map of module names to maps of their parameters");
  // checkKeys names the nearest known module ("did you mean 'MotionScript'?").
  modules.checkKeys(known);
  for (const auto& name : modules.keys()) {
    const ConfigNode section = modules[name];
    if (!section.isMap() && !section.isNull())
      section.failExpected("a map of " + name + "'s parameters (splkit modules lists them)");
  }
}

void checkBallSpeed(const ConfigNode& where, double vx, double vy) {
  const double speed = std::hypot(vx, vy);
  if (speed > kMaxBallSpeed)
    where.fail("a ball at " + readableNumber(speed) + " m/s is faster than any kick (at most " +
               readableNumber(kMaxBallSpeed) + " m/s; a NAO kicks a few m/s)");
  if (speed > kUnusualBallSpeed)
    log().warn("{}: a ball at {} m/s is faster than a NAO kicks (usually under {} m/s)",
               where.location().str(), readableNumber(speed), readableNumber(kUnusualBallSpeed));
}

void checkScenarioAgainstModels(const Scenario& s, const RobotDescription& robot,
                                const FieldDescription& field) {
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    const ScenarioRobot& r = s.robots[i];
    checkKnownPose(r.node.has("pose") ? r.node["pose"] : r.node, r.pose,
                   "robot " + std::to_string(i + 1) + ": ", robot);
    if (!r.node.has("at")) continue;  // the default robot of a scenario without teams
    checkOnCarpet(r.node["at"], r.at.head<2>(), field, "a robot at");
    checkClearOfPosts(r.node["at"], r.at.head<2>(), field, "a robot at");
  }
  const ConfigNode root = s.config.root();
  if (root["ball"].has("at")) checkOnCarpet(root["ball"]["at"], s.ball, field, "the ball at");
  for (const ScenarioEvent& e : s.events) {
    if (e.kind == ScenarioEvent::Kind::Kidnap) {
      const ConfigNode where = e.node["kidnap"];
      checkOnCarpet(where, e.values.head<2>(), field, "a kidnap to");
      checkClearOfPosts(where, e.values.head<2>(), field, "a kidnap to");
      checkKidnap(s, e, where);
    } else if (e.kind == ScenarioEvent::Kind::Ball) {
      checkOnCarpet(e.node["ball"], e.values.head<2>(), field, "the ball at");
    } else if (e.kind == ScenarioEvent::Kind::KickTo) {
      checkOnCarpet(e.node["kick_to"], e.values.head<2>(), field, "a kick to");
    }
  }
}

void checkModuleParameters(const ConfigNode& modules, const ModuleFactory& factory) {
  if (!modules.isMap()) return;
  for (const auto& name : modules.keys()) {
    // A module made only to read its section: configure() reads parameters, it needs no memory or body.
    if (const ModuleFactory::Entry* entry = factory.find(name)) entry->make()->configure(modules[name]);
  }
}

void checkScriptedPoses(const ConfigNode& modules, const RobotDescription& robot) {
  const ConfigNode steps = modules["MotionScript"]["steps"];
  if (!steps.isSequence()) return;  // MotionScript itself says what a script is
  for (const auto& step : steps.elements()) {
    // MotionEngine would log the unknown pose and keep the last one: the run would go on without it.
    if (step["pose"].isScalar())
      checkKnownPose(step["pose"], step["pose"].scalar(), "MotionScript step: ", robot);
  }
}

}  // namespace splkit
