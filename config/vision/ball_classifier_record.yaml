# Written by `splkit train-ball` beside the model it trained (docs/vision-real.md).
seed: 21
epochs: 30
hidden: 32
members: 3
mining_rounds: 2
rendered_frames: 1200
real_training_images: 23
patches: {real_ball: 1880, real_other: 14204, real_mined: 6908, rendered_ball: 10854, rendered_other: 154700}
held_back: {images: 11, balls: 4, found: 1, false_positives: 6}
