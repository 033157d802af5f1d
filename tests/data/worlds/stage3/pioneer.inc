# Pioneer-2DX-like robot in Stage 3.x syntax: one ranger with scount/spose/sview/ssize.

define p2dx_sonar ranger
(
  scount 16

  # pose of each transducer [xpos ypos heading]
  spose[0] [ 0.075 0.130 90 ]
  spose[1] [ 0.115 0.115 50 ]
  spose[2] [ 0.150 0.080 30 ]
  spose[3] [ 0.170 0.025 10 ]
  spose[4] [ 0.170 -0.025 -10 ]
  spose[5] [ 0.150 -0.080 -30 ]
  spose[6] [ 0.115 -0.115 -50 ]
  spose[7] [ 0.075 -0.130 -90 ]
  spose[8] [ -0.155 -0.130 -90 ]
  spose[9] [ -0.195 -0.115 -130 ]
  spose[10] [ -0.230 -0.080 -150 ]
  spose[11] [ -0.250 -0.025 -170 ]
  spose[12] [ -0.250 0.025 170 ]
  spose[13] [ -0.230 0.080 150 ]
  spose[14] [ -0.195 0.115 130 ]
  spose[15] [ -0.155 0.130 90 ]

  # field of view of each transducer [range_min range_max view_angle]
  sview [ 0 5.0 15 ]

  # size of each transducer [xsize ysize] in metres
  ssize [ 0.01 0.05 ]
)

define pioneer2dx position
(
  size [ 0.44 0.38 0.22 ]
  origin [ -0.04 0 0 0 ]
  gui_nose 1
  mass 23.0
  drive "diff"

  block
  (
    points 8
    point[0] [ -0.2 0.12 ]
    point[1] [ -0.2 -0.12 ]
    point[2] [ -0.12 -0.2555 ]
    point[3] [ 0.12 -0.2555 ]
    point[4] [ 0.2 -0.12 ]
    point[5] [ 0.2 0.12 ]
    point[6] [ 0.12 0.2555 ]
    point[7] [ -0.12 0.2555 ]
    z [ 0 0.22 ]
  )

  p2dx_sonar()
)

define sicklaser laser
(
  range_max 8.0
  fov 180.0
  samples 361
  size [ 0.156 0.155 0.19 ]
  color "blue"
)
