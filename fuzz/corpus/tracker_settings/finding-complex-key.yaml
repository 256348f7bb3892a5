tracker: pure-pursuit
params:
? tracker.lookahead-timex-lookaheadcker.min-lookahead: 0.2
  tracker.max-lokahead: 1.0
