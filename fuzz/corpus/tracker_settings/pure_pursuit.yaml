tracker: pure-pursuit
params:
  tracker.lookahead-time: 0.3
  tracker.min-lookahead: 0.2
  tracker.max-lookahead: 1.0
