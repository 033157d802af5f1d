<?xml version="1.0" encoding="UTF-8"?>
<!-- The thesis's construction controller (chapter 6.1.1) for 2 robot(s): collect green blocks,
     follow the arena wall clockwise (wall on the left) to the yellow building site, drop them
     against the wall. Priority = document order. The one custom behaviour, approach_free_block,
     steers by a blob's image column and range, which conditions cannot express. -->
<bbl>
  <Robots>
    <Robot name="robot1" host="localhost" port="6665"/>
    <Robot name="robot2" host="localhost" port="6666"/>
  </Robots>
  <Behaviours>
    <!-- on the site, facing the wall (or the blocks already there): drop the block and leave -->
    <Behaviour name="build_wall">
      <Conditions>
        <Condition type="gripper">
          <Constraint value="GRIPPER_HOLDING_OBJECT"/>
        </Condition>
        <Condition type="simulation">
          <Constraint value="SIM_ROBOT_IN_ZONE"/>
          <Constraint value="ZONE_BUILD_SITE"/>
        </Condition>
        <Condition type="sonar">
          <Constraint value="SONAR_DIRECTION_FRONT"/>
          <Constraint value="SONAR_MIN_RANGE_SMALLER_THAN"/>
          <Constraint value="VAR_BUILD_DIST"/>
        </Condition>
      </Conditions>
      <Calls>
        <Call behaviour="stop"/>
        <Call behaviour="gripper">
          <Argument value="GRIPPER_OPEN"/>
        </Call>
        <Call behaviour="leave_site"/>
      </Calls>
    </Behaviour>
    <!-- a procedure: back off, then turn away from the wall -->
    <Behaviour name="leave_site">
      <Calls>
        <Call behaviour="move">
          <Argument value="-0.3"/>
          <Argument value="0"/>
        </Call>
        <Call behaviour="wait">
          <Argument value="VAR_LEAVE_BACK_TIME"/>
        </Call>
        <Call behaviour="move">
          <Argument value="0"/>
          <Argument value="-90"/>
        </Call>
        <Call behaviour="wait">
          <Argument value="VAR_LEAVE_TURN_TIME"/>
        </Call>
      </Calls>
    </Behaviour>
    <!-- a block between the paddles (and not one of the wall): grasp it -->
    <Behaviour name="grab">
      <Conditions>
        <Condition type="gripper">
          <Constraint value="GRIPPER_NOT_HOLDING_OBJECT"/>
        </Condition>
        <Condition type="gripper">
          <Constraint value="GRIPPER_BEAM_BROKEN"/>
        </Condition>
        <Condition type="simulation" negate="true">
          <Constraint value="SIM_ROBOT_IN_ZONE"/>
          <Constraint value="ZONE_BUILD_SITE"/>
        </Condition>
      </Conditions>
      <Calls>
        <Call behaviour="stop"/>
        <Call behaviour="gripper">
          <Argument value="GRIPPER_CLOSE"/>
        </Call>
      </Calls>
    </Behaviour>
    <!-- another robot ahead while carrying: wait a random time, then edge away (thesis 6.1.1) -->
    <Behaviour name="robot_ahead">
      <Conditions>
        <Condition type="gripper">
          <Constraint value="GRIPPER_HOLDING_OBJECT"/>
        </Condition>
        <Condition type="laser">
          <Constraint value="LASER_DIRECTION_FRONT"/>
          <Constraint value="LASER_ROBOT_MIN_RANGE_SMALLER_THAN"/>
          <Constraint value="VAR_LASER_AVOID_ROBOT_DIST1"/>
        </Condition>
      </Conditions>
      <Calls>
        <Call behaviour="random_wait">
          <Argument value="VAR_RANDOM_WAIT_MIN"/>
          <Argument value="VAR_RANDOM_WAIT_MAX"/>
        </Call>
        <Call behaviour="move">
          <Argument value="0.1"/>
          <Argument value="VAR_AVOID_TURN"/>
        </Call>
      </Calls>
    </Behaviour>
    <!-- carrying and on the site: turn towards the wall to attach the block -->
    <Behaviour name="on_site">
      <Conditions>
        <Condition type="gripper">
          <Constraint value="GRIPPER_HOLDING_OBJECT"/>
        </Condition>
        <Condition type="simulation">
          <Constraint value="SIM_ROBOT_IN_ZONE"/>
          <Constraint value="ZONE_BUILD_SITE"/>
        </Condition>
      </Conditions>
      <Calls>
        <Call behaviour="move">
          <Argument value="VAR_BUILD_SITE_SPEED"/>
          <Argument value="VAR_BUILD_SITE_TURN"/>
        </Call>
      </Calls>
    </Behaviour>
    <!-- a green block that no robot holds (red gripper) and that is not built in yet (yellow site): go and get it -->
    <Behaviour name="approach_free_block" type="custom">
      <Argument value="COLOR_RED"/>
      <Argument value="COLOR_YELLOW"/>
      <Conditions>
        <Condition type="gripper">
          <Constraint value="GRIPPER_NOT_HOLDING_OBJECT"/>
        </Condition>
        <Condition type="blob">
          <Constraint value="COLOR_GREEN"/>
          <Constraint value="BLOB_NOT_NEAR_COLOR"/>
          <Constraint value="COLOR_RED"/>
        </Condition>
        <Condition type="blob">
          <Constraint value="COLOR_GREEN"/>
          <Constraint value="BLOB_NOT_NEAR_COLOR"/>
          <Constraint value="COLOR_YELLOW"/>
        </Condition>
      </Conditions>
    </Behaviour>
    <!-- obstacle ahead: turn right on the spot (keeps a wall on the left) -->
    <Behaviour name="avoid_front">
      <Conditions>
        <Condition type="sonar">
          <Constraint value="SONAR_DIRECTION_FRONT"/>
          <Constraint value="SONAR_MIN_RANGE_SMALLER_THAN"/>
          <Constraint value="VAR_AVOID_DIST"/>
        </Condition>
      </Conditions>
      <Calls>
        <Call behaviour="move">
          <Argument value="0"/>
          <Argument value="VAR_AVOID_TURN"/>
        </Call>
      </Calls>
    </Behaviour>
    <!-- obstacle front-right: veer left -->
    <Behaviour name="avoid_right">
      <Conditions>
        <Condition type="sonar">
          <Constraint value="SONAR_DIRECTION_NE"/>
          <Constraint value="SONAR_MIN_RANGE_SMALLER_THAN"/>
          <Constraint value="VAR_AVOID_DIST"/>
        </Condition>
      </Conditions>
      <Calls>
        <Call behaviour="move">
          <Argument value="0.1"/>
          <Argument value="VAR_AVOID_SIDE_TURN"/>
        </Call>
      </Calls>
    </Behaviour>
    <!-- not carrying, obstacle front-left: veer right -->
    <Behaviour name="avoid_left">
      <Conditions>
        <Condition type="gripper">
          <Constraint value="GRIPPER_NOT_HOLDING_OBJECT"/>
        </Condition>
        <Condition type="sonar">
          <Constraint value="SONAR_DIRECTION_NW"/>
          <Constraint value="SONAR_MIN_RANGE_SMALLER_THAN"/>
          <Constraint value="VAR_AVOID_DIST"/>
        </Condition>
      </Conditions>
      <Calls>
        <Call behaviour="move">
          <Argument value="0.1"/>
          <Argument value="VAR_AVOID_TURN"/>
        </Call>
      </Calls>
    </Behaviour>
    <!-- carrying, too near the wall on the left: steer away from it -->
    <Behaviour name="follow_wall_left">
      <Conditions>
        <Condition type="gripper">
          <Constraint value="GRIPPER_HOLDING_OBJECT"/>
        </Condition>
        <Condition type="sonar">
          <Constraint value="SONAR_DIRECTION_W"/>
          <Constraint value="SONAR_MIN_RANGE_SMALLER_THAN"/>
          <Constraint value="VAR_WALL_NEAR"/>
        </Condition>
      </Conditions>
      <Calls>
        <Call behaviour="move">
          <Argument value="VAR_FOLLOW_WALL_LEFT_SPEED"/>
          <Argument value="VAR_FOLLOW_WALL_LEFT_ANGLE"/>
        </Call>
      </Calls>
    </Behaviour>
    <!-- carrying, wall on the left at a good distance: straight on -->
    <Behaviour name="follow_wall">
      <Conditions>
        <Condition type="gripper">
          <Constraint value="GRIPPER_HOLDING_OBJECT"/>
        </Condition>
        <Condition type="sonar">
          <Constraint value="SONAR_DIRECTION_W"/>
          <Constraint value="SONAR_MIN_RANGE_SMALLER_THAN"/>
          <Constraint value="VAR_WALL_MID"/>
        </Condition>
      </Conditions>
      <Calls>
        <Call behaviour="move">
          <Argument value="VAR_FOLLOW_WALL_RIGHT_SPEED"/>
          <Argument value="0"/>
        </Call>
      </Calls>
    </Behaviour>
    <!-- carrying, the wall drifts away (both W and NW see it, so it is a wall and not a block): steer back -->
    <Behaviour name="follow_wall_right">
      <Conditions>
        <Condition type="gripper">
          <Constraint value="GRIPPER_HOLDING_OBJECT"/>
        </Condition>
        <Condition type="sonar">
          <Constraint value="SONAR_DIRECTION_W"/>
          <Constraint value="SONAR_MIN_RANGE_SMALLER_THAN"/>
          <Constraint value="VAR_WALL_FAR"/>
        </Condition>
        <Condition type="sonar">
          <Constraint value="SONAR_DIRECTION_NW"/>
          <Constraint value="SONAR_MIN_RANGE_SMALLER_THAN"/>
          <Constraint value="VAR_WALL_FAR_NW"/>
        </Condition>
      </Conditions>
      <Calls>
        <Call behaviour="move">
          <Argument value="VAR_FOLLOW_WALL_RIGHT_SPEED"/>
          <Argument value="VAR_FOLLOW_WALL_RIGHT_ANGLE"/>
        </Call>
      </Calls>
    </Behaviour>
    <!-- carrying, the wall was lost on the left (it cannot be far in a walled arena): curve back -->
    <Behaviour name="regain_wall">
      <Conditions>
        <Condition type="gripper">
          <Constraint value="GRIPPER_HOLDING_OBJECT"/>
        </Condition>
        <Condition type="sonar">
          <Constraint value="SONAR_DIRECTION_W"/>
          <Constraint value="SONAR_MIN_RANGE_SMALLER_THAN"/>
          <Constraint value="VAR_WALL_LOST"/>
        </Condition>
      </Conditions>
      <Calls>
        <Call behaviour="move">
          <Argument value="VAR_FOLLOW_WALL_RIGHT_SPEED"/>
          <Argument value="VAR_REGAIN_WALL_TURN"/>
        </Call>
      </Calls>
    </Behaviour>
    <!-- carrying, no wall on the left: drive straight until one is found -->
    <Behaviour name="find_wall">
      <Conditions>
        <Condition type="gripper">
          <Constraint value="GRIPPER_HOLDING_OBJECT"/>
        </Condition>
      </Conditions>
      <Calls>
        <Call behaviour="move">
          <Argument value="VAR_WANDER_SPEED"/>
          <Argument value="0"/>
        </Call>
      </Calls>
    </Behaviour>
    <!-- nothing else to do: drive on, curving slightly -->
    <Behaviour name="wander">
      <Conditions>
        <Condition type="gripper">
          <Constraint value="GRIPPER_NOT_HOLDING_OBJECT"/>
        </Condition>
      </Conditions>
      <Calls>
        <Call behaviour="move">
          <Argument value="VAR_WANDER_SPEED"/>
          <Argument value="VAR_WANDER_TURN"/>
        </Call>
      </Calls>
    </Behaviour>
  </Behaviours>
</bbl>
