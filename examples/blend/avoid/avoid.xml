<?xml version="1.0" encoding="UTF-8"?>
<!-- The avoid task (examples/avoid) with the blend arbiter: every behaviour whose condition
     holds contributes its move, weighted; the robot drives the weighted mean. -->
<bbl>
  <Robots>
    <Robot name="robot1" host="localhost" port="6665"/>
  </Robots>
  <Behaviours arbiter="blend">
    <Behaviour name="avoid_left" weight="VAR_AVOID_WEIGHT">
      <Conditions>
        <Condition type="sonar">
          <Constraint value="SONAR_DIRECTION_NW"/>
          <Constraint value="SONAR_MIN_RANGE_SMALLER_THAN"/>
          <Constraint value="VAR_AVOID_SONAR_MIN"/>
        </Condition>
      </Conditions>
      <Calls>
        <Call behaviour="move">
          <Argument value="0.1"/>
          <Argument value="-40"/>
        </Call>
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
        <Call behaviour="move">
          <Argument value="0.1"/>
          <Argument value="40"/>
        </Call>
      </Calls>
    </Behaviour>
    <Behaviour name="avoid_front" weight="VAR_AVOID_WEIGHT">
      <Conditions>
        <Condition type="sonar">
          <Constraint value="SONAR_DIRECTION_FRONT"/>
          <Constraint value="SONAR_MIN_RANGE_SMALLER_THAN"/>
          <Constraint value="VAR_WANDER_SONAR_MIN"/>
        </Condition>
      </Conditions>
      <Calls>
        <Call behaviour="move">
          <Argument value="0"/>
          <Argument value="40"/>
        </Call>
      </Calls>
    </Behaviour>
    <Behaviour name="wander" weight="VAR_WANDER_WEIGHT">
      <Conditions>
        <Condition type="sonar">
          <Constraint value="SONAR_DIRECTION_FRONT"/>
          <Constraint value="SONAR_MIN_RANGE_GREATER_THAN"/>
          <Constraint value="VAR_WANDER_SONAR_MIN"/>
        </Condition>
      </Conditions>
      <Calls>
        <Call behaviour="move">
          <Argument value="0.5"/>
          <Argument value="0"/>
        </Call>
      </Calls>
    </Behaviour>
  </Behaviours>
</bbl>
