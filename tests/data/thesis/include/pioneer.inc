# A Pioneer 2DX in Player/Stage 2.x syntax, written for Bebal Studio's tests (a look-alike of
# the include the thesis's avoid_example.world names): 2D poses [x y a], a polygon body, and a
# ring of 16 sonars at the Pioneer 2DX transducer poses.

define p2dx_sonar ranger
(
  scount 16
  # [x y heading] of each transducer
  spose[0]  [  0.075  0.130   90 ]
  spose[1]  [  0.115  0.115   50 ]
  spose[2]  [  0.150  0.080   30 ]
  spose[3]  [  0.170  0.025   10 ]
  spose[4]  [  0.170 -0.025  -10 ]
  spose[5]  [  0.150 -0.080  -30 ]
  spose[6]  [  0.115 -0.115  -50 ]
  spose[7]  [  0.075 -0.130  -90 ]
  spose[8]  [ -0.155 -0.130  -90 ]
  spose[9]  [ -0.195 -0.115 -130 ]
  spose[10] [ -0.230 -0.080 -150 ]
  spose[11] [ -0.250 -0.025 -170 ]
  spose[12] [ -0.250  0.025  170 ]
  spose[13] [ -0.230  0.080  150 ]
  spose[14] [ -0.195  0.115  130 ]
  spose[15] [ -0.155  0.130   90 ]
  # [range_min range_max view_angle]
  sview [ 0 5.0 15 ]
  ssize [ 0.01 0.05 ]
)

define pioneer2dx position
(
  size [ 0.44 0.38 ]
  origin [ -0.04 0.0 0.0 ]
  gui_nose 1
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
  drive "diff"
  p2dx_sonar()
)
