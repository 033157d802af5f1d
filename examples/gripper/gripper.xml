<?xml version="1.0" encoding="UTF-8"?>
<!-- The thesis's gripper experiment: find the green block, approach it (custom behaviour
     approach_block, thesis 5.5), close the gripper on it. -->
<bbl>
  <Robots>
    <Robot name="robot1" host="localhost" port="6665"/>
  </Robots>
  <Behaviours>
    <Behaviour name="grab">
      <Conditions>
        <Condition type="gripper"><Constraint value="GRIPPER_BEAM_BROKEN"/></Condition>
        <Condition type="gripper"><Constraint value="GRIPPER_IS_OPEN"/></Condition>
      </Conditions>
      <Calls>
        <Call behaviour="stop"/>
        <Call behaviour="gripper"><Argument value="GRIPPER_CLOSE"/></Call>
      </Calls>
    </Behaviour>
    <Behaviour name="approach_block" type="custom">
      <Conditions>
        <Condition type="gripper"><Constraint value="GRIPPER_NOT_HOLDING_OBJECT"/></Condition>
        <Condition type="blob"><Constraint value="COLOR_GREEN"/></Condition>
      </Conditions>
    </Behaviour>
    <Behaviour name="avoid_left">
      <Conditions>
        <Condition type="sonar">
          <Constraint value="SONAR_DIRECTION_NW"/>
          <Constraint value="SONAR_MIN_RANGE_SMALLER_THAN"/>
          <Constraint value="VAR_AVOID_SONAR_MIN"/>
        </Condition>
      </Conditions>
      <Calls>
        <Call behaviour="move"><Argument value="VAR_AVOID_SPEED"/><Argument value="-40"/></Call>
      </Calls>
    </Behaviour>
    <Behaviour name="avoid_right">
      <Conditions>
        <Condition type="sonar">
          <Constraint value="SONAR_DIRECTION_NE"/>
          <Constraint value="SONAR_MIN_RANGE_SMALLER_THAN"/>
          <Constraint value="VAR_AVOID_SONAR_MIN"/>
        </Condition>
      </Conditions>
      <Calls>
        <Call behaviour="move"><Argument value="VAR_AVOID_SPEED"/><Argument value="VAR_AVOID_ANGLE"/></Call>
      </Calls>
    </Behaviour>
    <Behaviour name="avoid_front">
      <Conditions>
        <Condition type="sonar">
          <Constraint value="SONAR_DIRECTION_FRONT"/>
          <Constraint value="SONAR_MIN_RANGE_SMALLER_THAN"/>
          <Constraint value="VAR_AVOID_SONAR_MIN"/>
        </Condition>
      </Conditions>
      <Calls>
        <Call behaviour="move"><Argument value="0"/><Argument value="VAR_AVOID_ANGLE"/></Call>
      </Calls>
    </Behaviour>
    <Behaviour name="wander">
      <Conditions>
        <Condition type="gripper"><Constraint value="GRIPPER_NOT_HOLDING_OBJECT"/></Condition>
      </Conditions>
      <Calls>
        <Call behaviour="move"><Argument value="VAR_WANDER_SPEED"/><Argument value="0"/></Call>
      </Calls>
    </Behaviour>
  </Behaviours>
</bbl>
