<?xml version="1.0" encoding="UTF-8"?>
<!-- The thesis's gripper experiment (examples/gripper) with the blend arbiter: approaching the
     green block, avoiding obstacles and wandering blend their moves by weight; grab (stop, then
     close the gripper) is exclusive and comes first, so it wins as under priority. -->
<bbl>
  <Robots>
    <Robot name="robot1" host="localhost" port="6665"/>
  </Robots>
  <Behaviours arbiter="blend">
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
    <Behaviour name="approach_block" type="custom" weight="VAR_APPROACH_WEIGHT">
      <Conditions>
        <Condition type="gripper"><Constraint value="GRIPPER_NOT_HOLDING_OBJECT"/></Condition>
        <Condition type="blob"><Constraint value="COLOR_GREEN"/></Condition>
      </Conditions>
    </Behaviour>
    <Behaviour name="avoid_left" weight="VAR_AVOID_WEIGHT">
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
    <Behaviour name="avoid_right" weight="VAR_AVOID_WEIGHT">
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
    <Behaviour name="avoid_front" weight="VAR_AVOID_WEIGHT">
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
    <Behaviour name="wander" weight="VAR_WANDER_WEIGHT">
      <Conditions>
        <Condition type="gripper"><Constraint value="GRIPPER_NOT_HOLDING_OBJECT"/></Condition>
      </Conditions>
      <Calls>
        <Call behaviour="move"><Argument value="VAR_WANDER_SPEED"/><Argument value="0"/></Call>
      </Calls>
    </Behaviour>
  </Behaviours>
</bbl>
