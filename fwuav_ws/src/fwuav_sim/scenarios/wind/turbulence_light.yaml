# Dryden turbulence (light) for a vehicle of this size at 2 m above the ground: MIL-F-8785C's
# low-altitude scale lengths (L_w = h = 2 m, L_u = L_v = h / (0.177 + 0.000823 h)^1.2 = 15.4 m with h in
# ft) and intensity ratios (sigma_u = sigma_v = sigma_w / (0.177 + 0.000823 h)^0.4 ~ 2 sigma_w), with
# sigma_w = 0.01 m/s chosen for a butterfly's air (the standard's "light", 15 kt at 20 ft, would be sigma_w ~ 0.8 m/s:
# nothing this vehicle flies in; at sigma_w = 0.05 m/s no controller here keeps it in the air: docs/wind.md). The frozen field passes at 1 m/s (the Dryden forms need a speed; a
# hovering vehicle has none of its own). Seeded: the same seed, the same bits. docs/model.md §4.4.
turbulence:
  sigma_mps: [0.02, 0.02, 0.01]
  length_m: [15.4, 15.4, 2.0]
  speed_mps: 1.0
  heading_rad: 0.0
  seed: 0
