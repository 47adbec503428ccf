name: malformed
duration: 2
modules: {MotionScript: [
  steps
