# Bebal Studio: a Pioneer-2DX-like robot (Stage 4 syntax), written for Bebal Studio.
# Body 0.44 x 0.38 m, max 1 m/s and 100 deg/s, 16 sonars at the Pioneer 2DX poses (0-5 m).

define bebal_sonar sensor
(
  range [ 0.0 5.0 ]
  fov 15
  samples 1
)

define bebal_sonar_ring ranger
(
  # front ring: 90, 50, 30, 10, -10, -30, -50, -90 degrees
  bebal_sonar( pose [ 0.075  0.130 0  90 ] )
  bebal_sonar( pose [ 0.115  0.115 0  50 ] )
  bebal_sonar( pose [ 0.150  0.080 0  30 ] )
  bebal_sonar( pose [ 0.170  0.025 0  10 ] )
  bebal_sonar( pose [ 0.170 -0.025 0 -10 ] )
  bebal_sonar( pose [ 0.150 -0.080 0 -30 ] )
  bebal_sonar( pose [ 0.115 -0.115 0 -50 ] )
  bebal_sonar( pose [ 0.075 -0.130 0 -90 ] )
  # rear ring: -90, -130, -150, -170, 170, 150, 130, 90 degrees
  bebal_sonar( pose [ -0.155 -0.130 0  -90 ] )
  bebal_sonar( pose [ -0.195 -0.115 0 -130 ] )
  bebal_sonar( pose [ -0.200 -0.080 0 -150 ] )
  bebal_sonar( pose [ -0.210 -0.025 0 -170 ] )
  bebal_sonar( pose [ -0.210  0.025 0  170 ] )
  bebal_sonar( pose [ -0.200  0.080 0  150 ] )
  bebal_sonar( pose [ -0.195  0.115 0  130 ] )
  bebal_sonar( pose [ -0.155  0.130 0   90 ] )
)

define bebal_pioneer position
(
  size [ 0.44 0.38 0.22 ]
  color "blue"
  drive "diff"
  # [xmin xmax ymin ymax zmin zmax amin amax]: m/s and deg/s
  velocity_bounds [ -1 1 0 0 0 0 -100 100 ]
  acceleration_bounds [ -2 2 0 0 0 0 -460 460 ]
  bebal_sonar_ring()
)
