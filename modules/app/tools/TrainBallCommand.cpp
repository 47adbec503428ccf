// `splkit train-ball`: trains the ball classifier (BallTraining.h) and writes the model file.

#include <filesystem>
#include <iostream>
#include <set>
#include <sstream>

#include "framework/BoundedFile.h"
#include "framework/Config.h"
#include "modules/app/CliChecks.h"
#include "modules/app/Command.h"
#include "modules/app/OutputFile.h"
#include "modules/app/Paths.h"
#include "modules/app/tools/BallEvaluation.h"
#include "modules/app/tools/BallTraining.h"
#include "modules/app/tools/ImageInput.h"
#include "modules/app/tools/RealNaoSet.h"
#include "modules/app/tools/VisionTool.h"
#include "modules/field/FieldConfig.h"
#include "perception/vision/BallDetector.h"
#include "perception/vision/FieldBoundary.h"

namespace splkit {

namespace {

struct TrainBallOptions {
  std::string real;    // ../shared/data/real-nao; empty: beside the repository
  std::string split;   // empty: config/vision/real_nao_split.yaml
  std::string out;     // empty: config/vision/ball_classifier.txt
  std::string record;  // empty: beside the model, ball_classifier_record.yaml
  BallTrainingOptions training;
  int folds = 0;  // > 1: cross-validate on the training part instead of writing a model
};

// A labelled image's boxes as the evaluation takes them (ignored boxes marked difficult).
CocoImage cocoImage(const LabelledImage& image) {
  CocoImage coco;
  coco.fileName = image.path;
  for (const cv::Rect2d& r : image.balls)
    coco.balls.push_back({0, r.x, r.y, r.width, r.height, false, false});
  for (const cv::Rect2d& r : image.ignore)
    coco.balls.push_back({0, r.x, r.y, r.width, r.height, true, false});
  return coco;
}

// The detector with a given classifier on one image of the set, matched against its boxes.
ImageEvaluation evaluateOn(const LabelledImage& image, const vision::BallClassifier& model) {
  const LoadedImage loaded = loadVisionImage(image.path, "");
  vision::BallParameters params;
  params.minProbability = 0.5;  // the figures at higher thresholds are taken from these
  const vision::BallDetector detector(params, std::make_shared<vision::BallClassifier>(model));
  const vision::YuyvView view(loaded.yuyv.data(), loaded.width, loaded.height);
  std::vector<BallDetection> found;
  for (const auto& b : detector.detectInImage(view, vision::fieldBoundaryWithoutPose(view)))
    found.push_back({b.pixel.x(), b.pixel.y(), b.radiusPx, b.confidence});
  return matchBalls(cocoImage(image), found);
}

// K-fold cross-validation over the training images (fold k: every K-th image), each fold's model trained
// on the other folds plus the rendered frames: how tuning is judged without touching the held-back part.
int crossValidate(const std::vector<LabelledImage>& training, const FieldDescription& field,
                  const TrainBallOptions& o) {
  PatchSet rendered;
  addRenderedPatches(field, o.training, rendered);
  std::vector<ImageEvaluation> all;
  for (int k = 0; k < o.folds; ++k) {
    std::vector<LabelledImage> fit, test;
    for (std::size_t i = 0; i < training.size(); ++i)
      (static_cast<int>(i % o.folds) == k ? test : fit).push_back(training[i]);
    PatchSet patches = rendered;
    addRealPatches(fit, o.training, patches);
    const vision::BallClassifier model = trainWithMining(patches, fit, field, o.training);
    for (const LabelledImage& image : test)
      all.push_back(evaluateOn(image, model));
  }
  for (double threshold : {0.7, 0.8, 0.9, 0.95, 0.97}) {
    std::vector<ImageEvaluation> strict;
    for (const ImageEvaluation& im : all) {
      std::vector<BallDetection> kept;
      for (const BallDetection& d : im.detections)
        if (d.confidence >= threshold) kept.push_back(d);
      strict.push_back(matchBalls(im.image, kept));
    }
    const BallEvaluation s = summarise(strict);
    std::cout << "train-ball: at confidence " << threshold << ": recall " << s.recall << ", precision "
              << s.precision << ", false positives per image " << s.falsePositivesPerImage << "\n";
  }
  const BallEvaluation e = summarise(all);
  for (const ImageEvaluation& im : e.images) {
    for (std::size_t b = 0; b < im.image.balls.size(); ++b)
      if (im.missed(b)) std::cout << "  missed " << im.image.fileName << "\n";
    for (std::size_t d = 0; d < im.detections.size(); ++d)
      if (im.verdicts[d] == DetectionVerdict::FalsePositive)
        std::cout << "  false positive " << im.image.fileName << " at " << im.detections[d].u << ","
                  << im.detections[d].v << " r " << im.detections[d].radius << " p "
                  << im.detections[d].confidence << "\n";
  }
  std::cout << "train-ball: " << o.folds << "-fold cross-validation on " << training.size()
            << " training images: recall " << e.recall << " (" << e.found << "/" << e.balls << "), precision "
            << e.precision << ", false positives per image " << e.falsePositivesPerImage << "\n";
  return 0;
}

// The held-back part as the new model scores it (measured, never used to choose anything).
BallEvaluation heldBackScores(const RealNaoSet& set, const std::string& model) {
  std::vector<ImageEvaluation> images;
  const BallFinder finder = poseFreeBallFinder(model);
  for (const LabelledImage& image : set.part(RealNaoPart::HeldBack)) {
    const LoadedImage loaded = loadVisionImage(image.path, "");
    images.push_back(matchBalls(cocoImage(image), finder(loaded.bgr)));
  }
  return summarise(images);
}

// What the model was trained from and how it scored the held-back part: a test checks the shipped model
// against it (tests/unit/modules/app/BallModelTest.cpp), and CI retrains and compares the bytes.
std::string trainingRecord(const TrainBallOptions& o, std::size_t images, const PatchSet& p,
                           const BallEvaluation& e) {
  std::ostringstream r;
  r << "# Written by `splkit train-ball` beside the model it trained (docs/vision-real.md).\n"
    << "seed: " << o.training.seed << "\nepochs: " << o.training.mlp.epochs
    << "\nhidden: " << o.training.mlp.hidden << "\nmembers: " << o.training.members
    << "\nmining_rounds: " << o.training.miningRounds << "\nrendered_frames: " << o.training.renderedFrames
    << "\nreal_training_images: " << images << "\npatches: {real_ball: " << p.realPositives
    << ", real_other: " << p.realNegatives << ", real_mined: " << p.minedNegatives
    << ", rendered_ball: " << p.renderedPositives << ", rendered_other: " << p.renderedNegatives << "}\n"
    << "held_back: {images: " << e.images.size() << ", balls: " << e.balls << ", found: " << e.found
    << ", false_positives: " << e.falsePositives << "}\n";
  return r.str();
}

int runTrainBall(const TrainBallOptions& o, const std::filesystem::path& configDir) {
  const RealNaoSet set =
      loadRealNaoSet(o.real.empty() ? defaultRealNaoDir(configDir).string() : o.real,
                     o.split.empty() ? (configDir / "vision" / "real_nao_split.yaml").string() : o.split);
  const std::vector<LabelledImage> training = set.part(RealNaoPart::Training);
  const FieldDescription field =
      fieldFromConfig(Config::loadFile((configDir / "fields" / "spl2025.yaml").string()).root()["field"]);
  if (o.folds > 1) return crossValidate(training, field, o);
  PatchSet patches;
  addRealPatches(training, o.training, patches);
  addRenderedPatches(field, o.training, patches);
  std::cout << "train-ball: " << training.size() << " real training images; patches: real "
            << patches.realPositives << " ball / " << patches.realNegatives << " not, rendered "
            << patches.renderedPositives << " / " << patches.renderedNegatives << "\n";
  const vision::BallClassifier model = trainWithMining(patches, training, field, o.training);
  std::cout << "train-ball: " << patches.minedNegatives << " hard negative patches mined\n";
  const std::string out = o.out.empty() ? (configDir / "vision" / "ball_classifier.txt").string() : o.out;
  writeFileAtomically(out, model.serialize());
  std::cout << "train-ball: wrote " << out << "\n";
  const std::string record =
      o.record.empty() ? (std::filesystem::path(out).parent_path() / "ball_classifier_record.yaml").string()
                       : o.record;
  writeFileAtomically(record, trainingRecord(o, training.size(), patches, heldBackScores(set, out)));
  std::cout << "train-ball: wrote " << record << "\n";
  return 0;
}

class TrainBallCommand : public Command {
 public:
  CLI::App* add(CLI::App& app) override {
    auto* c = app.add_subcommand("train-ball",
                                 "Train the ball classifier from real labelled images and rendered frames");
    c->add_option("--real", o_.real,
                  "The real images (COCO annotations.json inside; default ../shared/data/real-nao)");
    c->add_option("--split", o_.split, "The held-back list (default config/vision/real_nao_split.yaml)");
    c->add_option("--out", o_.out, "The model file (default config/vision/ball_classifier.txt)");
    c->add_option("--record", o_.record, "The training record (default: beside the model)");
    c->add_option("--seed", o_.training.seed, "Seed")->capture_default_str()->check(unsignedWhole());
    c->add_option("--epochs", o_.training.mlp.epochs, "Training epochs")
        ->capture_default_str()
        ->check(wholeWithin(1, 1000));
    c->add_option("--hidden", o_.training.mlp.hidden, "Hidden units")
        ->capture_default_str()
        ->check(wholeWithin(1, 256));
    c->add_option("--members", o_.training.members, "Perceptrons in the ensemble")
        ->capture_default_str()
        ->check(wholeWithin(1, 16));
    c->add_option("--mining-rounds", o_.training.miningRounds,
                  "Retrainings with the hard negatives the last model let through")
        ->capture_default_str()
        ->check(wholeWithin(0, 10));
    c->add_option("--mining-rendered", o_.training.miningRenderedFrames,
                  "Rendered frames mined for hard negatives (the first of --rendered)")
        ->capture_default_str()
        ->check(wholeWithin(0, 100000));
    c->add_option("--rendered", o_.training.renderedFrames, "Rendered frames")
        ->capture_default_str()
        ->check(wholeWithin(0, 100000));
    c->add_option("--cross-validate", o_.folds,
                  "K: K-fold cross-validation on the training part; writes nothing")
        ->check(wholeWithin(2, 100));
    return c;
  }
  int run(const GlobalOptions& globals) override {
    return runTrainBall(o_, findConfigDir(globals.configDir));
  }

 private:
  TrainBallOptions o_;
};

}  // namespace

std::unique_ptr<Command> trainBallCommand() {
  return std::make_unique<TrainBallCommand>();
}

}  // namespace splkit
