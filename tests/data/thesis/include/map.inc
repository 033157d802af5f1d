# A floorplan model in Player/Stage 2.x syntax (Bebal Studio test data).
define map model
(
  color "black"
  boundary 1
  gui_nose 0
  gui_grid 1
  gui_movemask 0
  gui_outline 0
  gripper_return 0
)
