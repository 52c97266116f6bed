seed: 0
level:
  fell: false
  steps: 10
  x_over_l_by_pp: [0.7481307863844104, 1.005599124170997, 1.0619881081128686, 1.0455591160844186, 1.2501876276279886, 1.5051555852175829,
    1.5706530676675232, 1.553394360848466]
  df_by_pp: [0.43799999999999956, -18.106, -15.052, -5.474, -0.3040000000000003, -18.718, -17.154, -7.756000000000001]
  support_margin: {raw_min_m: -0.060856238108135376, window_min_m: 0.006849144775555344, raw_nonpositive_fraction: 0.0048}
'+3':
  hold_fell: false
  hold_s: 60.004000000000005
  x_over_l_by_pp: [null, 0.8291159079839308, 0.8969862117932333, null, null, null, null, null]
  fall_reason: ''
  walk_fell: false
  walk_steps: 1
  walk_x_over_l_by_pp: [0.5741869224622917, 0.8291159079839308, 0.8969862117932333, 0.8966425115226493, 1.0839377448539864,
    1.2923020058125971, 1.4015161430042051, 1.381570349451306]
'+5':
  hold_fell: false
  hold_s: 60.004000000000005
  x_over_l_by_pp: [null, 0.7102786064825442, 0.7839399340943541, null, null, null, null, null]
  fall_reason: ''
  walk_fell: false
  walk_steps: 1
  walk_x_over_l_by_pp: [0.4565850172957237, 0.7102786064825442, 0.7839399340943541, 0.7867194850368358, 0.9689666904190662,
    1.2055257455349095, 1.2879076521912585, 1.2336974769115412]
'+7':
  hold_fell: true
  hold_s: -2.799999999999999
  x_over_l_by_pp: [null, 0.5995487251651539, null, null, null, null, null, null]
  fall_reason: torso tilt 79.3 deg from the ground normal
'-3':
  hold_fell: true
  hold_s: 1.6800000000000015
  x_over_l_by_pp: [null, 1.1674469673839942, 1.2450518512216875, null, null, null, null, null]
  fall_reason: torso tilt 75.6 deg from the ground normal
