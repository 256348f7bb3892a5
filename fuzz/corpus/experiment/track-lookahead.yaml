# Controller tuning with the experiment machinery (docs/experiments.md, docs/tracker.md): the
# pure pursuit's look-ahead time on the dogleg path, on flat ground and on hills, with the true
# pose and with dead reckoning. 12 tracking runs, about 4 s with --jobs 2 on 2 cores;
# `autoscan experiment report` plots the cross-track error along the path per setting.
kind: track
name: track-lookahead
worlds: [worlds/flat.yaml, worlds/hills.yaml]
paths: [worlds/paths/dogleg.csv]
params:
  tracker.lookahead-time: [0.6, 0.9, 1.2]
combinations:
  - {localization.mode: truth}
  - {localization.mode: odometry}
