pi_controller:
  ros__parameters:
    p: [60.0]
    i: [120.0]
