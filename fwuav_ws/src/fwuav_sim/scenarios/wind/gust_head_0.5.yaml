# A 1 - cos discrete gust (MIL-F-8785C 3.7.4 / CS-25.341) of 0.5 m/s peak: a headwind (the air moving south, against a vehicle facing north).
# It starts at 0.3 s (about 3 flapping periods) and lasts 0.2 s (about 2 periods), so it peaks at 0.4 s.
# docs/model.md §4.4, docs/wind.md; ./fwuav demo --wind wind/gust_head_0.5 --periods 12 (a flight past 0.5 s)
gusts:
  - amplitude_mps: 0.5
    direction: [-1.0, 0.0, 0.0]
    onset_s: 0.3
    duration_s: 0.2
