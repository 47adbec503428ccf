# Field boundary labels for real NAO camera images (issue 21). The images are NOT in this repository:
# they are in ../shared/data/real-nao/images (sources and licences in its README.md; paths below are
# relative to ../shared/data/real-nao). These labels are our own work, made by eye by the splkit field
# engineer (wt-field session, issue 21) on each 640x480 image shown with a 40 px grid and on 2x zoomed
# crops of the carpet's upper edge, then checked on an overlay of the polyline.
#
# boundary: the upper edge of the carpet (green, including the carpet beyond the field lines) as a
# polyline of (u, v) pixels, left to right, straight between points and flat beyond the ends, drawn
# behind robots, people and balls standing in front of it (where the carpet's edge would be). "none":
# the carpet reaches above the image top everywhere (the boundary is v = 0).
# Expected error: about +-4 px where the edge is sharp, up to +-10 px where it is blurred, dim or hidden
# behind robots and people over a long stretch (htwk 00051659, hulks 00123, 00276).
# None of these images is held back (config/vision/real_nao_split.yaml); the boundary estimator's
# parameters were chosen on them. Read by tests/unit/perception/vision/FieldBoundaryTest.cpp.
images:
  - {file: images/htwk_ChinaTest2015GAB03B_AnyBallTest3_00049806_U.png, boundary: [[0, 70], [320, 88], [640, 106]]}
  - {file: images/htwk_ChinaTest2015GAB03B_AnyBallTest3_00051659_U.png, boundary: [[0, 108], [320, 104], [640, 102]]}
  - {file: images/hulks_seg_00096.png, boundary: [[0, 252], [400, 228], [640, 215]]}
  - {file: images/hulks_seg_00104.png, boundary: [[0, 77], [320, 77], [640, 76]]}
  - {file: images/hulks_seg_00123.png, boundary: [[0, 55], [160, 48], [320, 40], [480, 42], [640, 50]]}
  - {file: images/hulks_seg_00131.png, boundary: none}
  - {file: images/hulks_seg_00136.png, boundary: [[0, 90], [320, 72], [480, 60], [640, 48]]}
  - {file: images/hulks_seg_00165.png, boundary: none}
  - {file: images/hulks_seg_00189.png, boundary: [[0, 80], [320, 80], [640, 80]]}
  - {file: images/hulks_seg_00211.png, boundary: [[0, 250], [320, 243], [640, 237]]}
  - {file: images/hulks_seg_00254.png, boundary: [[0, 297], [320, 293], [640, 290]]}
  - {file: images/hulks_seg_00256.png, boundary: [[0, 35], [320, 40], [640, 30]]}
  - {file: images/hulks_seg_00268.png, boundary: [[0, 67], [320, 66], [640, 65]]}
  - {file: images/hulks_seg_00276.png, boundary: [[0, 40], [320, 35], [640, 30]]}
  - {file: images/hulks_seg_00285.png, boundary: [[0, 258], [320, 250], [640, 255]]}
  - {file: images/hulks_seg_00298.png, boundary: [[0, 228], [320, 222], [640, 225]]}
  - {file: images/hulks_seg_00330.png, boundary: [[0, 105], [320, 102], [640, 100]]}
