# Written by `splkit train-ball` beside the model it trained (docs/vision-real.md).
seed: 21
epochs: 30
hidden: 32
members: 3
rendered_frames: 1200
real_training_images: 23
patches: {real_ball: 1880, real_other: 13580, rendered_ball: 10552, rendered_other: 146760}
held_back: {images: 11, balls: 4, found: 0, false_positives: 0}
