# An 8 x 8 m walled arena with two obstacles (Stage 4.x syntax).
define wall model
(
  color "gray20"
  obstacle_return 1
  ranger_return 1
  gui_move 0
)

size [ 9 9 ]
interval_sim 100
quit_time 600

window ( size [ 600 600 ] scale 60 center [ 0 0 ] )

wall( name "north" pose [ 0 4 0 0 ] size [ 8.2 0.2 0.5 ] )
wall( name "south" pose [ 0 -4 0 0 ] size [ 8.2 0.2 0.5 ] )
wall( name "east" pose [ 4 0 0 0 ] size [ 0.2 8.2 0.5 ] )
wall( name "west" pose [ -4 0 0 0 ] size [ 0.2 8.2 0.5 ] )
wall( name "pillar" pose [ 1.5 1.0 0 30 ] size [ 1.0 1.0 0.5 ] )
wall( name "bar" pose [ -1.5 1.5 0 0 ] size [ 2.0 0.3 0.5 ] )
