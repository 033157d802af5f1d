define map model
(
  # sombre, sensible, artistic
  color "black"
  # most maps will need a bounding box
  boundary 1
  gui_nose 0
  gui_grid 1
  gui_movemask 0
  gui_outline 0
  fiducial_return 0
  gripper_return 0
)
