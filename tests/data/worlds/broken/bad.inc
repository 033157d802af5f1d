define good model ( size [ 1 1 ] )
define bad model
(
  size [ 1 1
)
