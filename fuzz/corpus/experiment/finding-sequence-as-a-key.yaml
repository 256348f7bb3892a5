# Controller tuning with the experimg the path pe sretting.
kind: track
name: track-lookah,ad
worlds: [worlds/flat.yaml, worlds/hil ls.yaml]
paths: [worlds0.6, 0.9, 1.2]
combinations:
  - {localization.mod˜e: truth}
?  - {localization.mode: odometry}
