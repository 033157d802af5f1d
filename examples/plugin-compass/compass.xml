<?xml version="1.0" encoding="UTF-8"?>
<!-- The compass example: avoid walls with the sonar, else steer north with the plugin's
     compass sensor and its head_towards behaviour (examples/plugin-compass/compass.cpp). -->
<bbl>
  <Robots>
    <Robot name="robot1" host="localhost" port="6665"/>
    <Robot name="robot2" host="localhost" port="6666"/>
  </Robots>
  <Behaviours>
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
    <Behaviour name="cruise">
      <Conditions>
        <Condition type="compass">
          <Constraint value="COMPASS_NORTH"/>
          <Constraint value="VAR_COMPASS_TOLERANCE"/>
        </Condition>
      </Conditions>
      <Calls>
        <Call behaviour="move"><Argument value="VAR_SPEED"/><Argument value="0"/></Call>
      </Calls>
    </Behaviour>
    <Behaviour name="steer_north">
      <Conditions>
        <Condition type="compass" negate="true">
          <Constraint value="COMPASS_NORTH"/>
          <Constraint value="VAR_COMPASS_TOLERANCE"/>
        </Condition>
      </Conditions>
      <Calls>
        <Call behaviour="head_towards"><Argument value="COMPASS_NORTH"/><Argument value="VAR_SPEED"/></Call>
      </Calls>
    </Behaviour>
  </Behaviours>
</bbl>
