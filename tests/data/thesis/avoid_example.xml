<?xml version="1.0" encoding="UTF-8"?>
<bbl>
<Robots>
  <Robot name="robot1" host="localhost" port="6665" />
</Robots>
<Behaviours>
  <Behaviour name="avoid_left">
    <Conditions>
      <Condition type="sonar">
        <Constraint value="SONAR_DIRECTION_NW" />
        <Constraint value="SONAR_MIN_RANGE_SMALLER_THAN" />
        <Constraint value="VAR_AVOID_SONAR_MIN" />
      </Condition>
</Conditions>
<Calls>
  <Call behaviour="move">
    <Argument value="VAR_AVOID_LEFT_MOVE_SPEED" />
    <Argument value="VAR_AVOID_LEFT_MOVE_ANGLE" />
  </Call>
</Calls>
</Behaviour>
<Behaviour name="avoid_right">
  <Conditions>
    <Condition type="sonar">
      <Constraint value="SONAR_DIRECTION_NE" />
      <Constraint value="SONAR_MIN_RANGE_SMALLER_THAN" />
      <Constraint value="VAR_AVOID_SONAR_MIN" />
    </Condition>
  </Conditions>
  <Calls>
    <Call behaviour="move">
      <Argument value="VAR_AVOID_RIGHT_MOVE_SPEED" />
      <Argument value="VAR_AVOID_RIGHT_MOVE_ANGLE" />
    </Call>
  </Calls>
</Behaviour>
<Behaviour name="wander">
  <Conditions>
    <Condition type="sonar">
      <Constraint value="SONAR_DIRECTION_FRONT" />
      <Constraint value="SONAR_MIN_RANGE_GREATER_THAN" />
      <Constraint value="VAR_AVOID_SONAR_MIN" />
    </Condition>
  </Conditions>
  <Calls>
    <Call behaviour="move">
      <Argument value="1.0" />
      <Argument value="0.0" />
    </Call>
  </Calls>
</Behaviour>
</Behaviours>
</bbl>
