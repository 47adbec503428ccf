# The split of ../shared/data/real-nao (docs/vision-real.md): the held-back images are never used to
# train or tune anything and are only measured (`splkit bench vision`, real_held_back_*). Chosen once as
# every third image in file-name order (4 of its 16 balls, 7 of its 18 empty images) and kept so by
# name: images added to the set later go to training unless listed here.
held_back:
  - images/htwk_ChinaTest2015GAB03B_AnyBallTest3_00070111_U.png
  - images/hulks_seg_00122.png
  - images/hulks_seg_00133.png
  - images/hulks_seg_00159.png
  - images/hulks_seg_00171.png
  - images/hulks_seg_00253.png
  - images/hulks_seg_00257.png
  - images/hulks_seg_00284.png
  - images/hulks_seg_00326.png
  - images/hulks_seg_00347.png
  - images/hulks_seg_00593.png
