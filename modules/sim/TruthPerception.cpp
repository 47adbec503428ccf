#include "modules/sim/TruthPerception.h"

#include <stdexcept>

#include "field/FieldDescription.h"
#include "framework/Services.h"

namespace splkit {

TruthPerception::TruthPerception() : Module(kName, kDescription) {}

void TruthPerception::init() {
  const Services* services = environment().services;
  const FieldDescription* field = services ? services->find<const FieldDescription>() : nullptr;
  if (field == nullptr)
    throw std::runtime_error(
        "TruthPerception needs the field model (a FieldDescription service, which RobotController and "
        "provideModels read from the 'field' section of the run's configuration)");
  perceiver_.emplace(*field, percepts_());
  random_ = Random(seed_() * 0x2545F4914F6CDD1DULL + 0x7275746850ULL);
}

void TruthPerception::cycle() {
  const SimTruth* t = truth_().get();
  if (t == nullptr) return;
  TruthView view;
  Eigen::Isometry3d torso = Eigen::Isometry3d::Identity();
  torso.translation() = t->torso;
  torso.linear() = (Eigen::AngleAxisd(t->torsoRpy.z(), Eigen::Vector3d::UnitZ()) *
                    Eigen::AngleAxisd(t->torsoRpy.y(), Eigen::Vector3d::UnitY()) *
                    Eigen::AngleAxisd(t->torsoRpy.x(), Eigen::Vector3d::UnitX()))
                       .toRotationMatrix();
  view.torsoToField = torso;
  view.cameraToField[0].matrix() = t->topCameraToField;
  view.cameraToField[1].matrix() = t->bottomCameraToField;
  view.balls.push_back(t->ball);
  if (const SimRobotsTruth* others = others_().get()) {
    for (const SimRobotTruth& r : others->robots) {
      TruthRobot tr;
      tr.torsoToField.matrix() = r.torsoToField;
      tr.jersey = r.jersey;
      view.robots.push_back(tr);
    }
  }
  ++sequence_;
  for (vision::Camera c : {vision::Camera::Top, vision::Camera::Bottom}) {
    vision::CameraPercepts percepts = perceiver_->perceive(c, view, random_);
    percepts.time = t->time;
    percepts.sequence = sequence_;
    (c == vision::Camera::Top ? top_ : bottom_).set(std::move(percepts));
  }
}

}  // namespace splkit
