# Pioneer 2DX as Player/Stage 2.x wrote it: 2D poses [x y a], polygon bodies.

define p2dx_sonar ranger
(
  scount 16
  # define the pose of each transducer [xpos ypos heading]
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
  # define the field of view of each transducer [range_min range_max view_angle]
  sview [0 5.0 15]
  # define the size of each transducer [xsize ysize] in meters
  ssize [0.01 0.05]
)

define pioneer2dx position
(
  # actual size
  size [0.44 0.38]
  # the pioneer's center of rotation is offset from its center of area
  origin [-0.04 0.0 0.0]
  # draw a nose on the robot so we can see which way it points
  gui_nose 1
  # estimated mass in KG
  mass 15.0
  # this polygon approximates the shape of a pioneer
  polygons 1
  polygon[0].points 8
  polygon[0].point[0] [  0.23  0.05 ]
  polygon[0].point[1] [  0.15  0.15 ]
  polygon[0].point[2] [ -0.15  0.15 ]
  polygon[0].point[3] [ -0.23  0.05 ]
  polygon[0].point[4] [ -0.23 -0.05 ]
  polygon[0].point[5] [ -0.15 -0.15 ]
  polygon[0].point[6] [  0.15 -0.15 ]
  polygon[0].point[7] [  0.23 -0.05 ]
  # differential steering model
  drive "diff"
  # use the sonar array defined above
  p2dx_sonar()
)
