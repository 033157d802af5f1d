define color_of_team model ( color "team red" size [ 0.05 0.05 0.05 ] )
