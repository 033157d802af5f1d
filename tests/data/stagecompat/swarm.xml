<?xml version="1.0" encoding="UTF-8"?>
<bbl>
<Robots>
  <Robot name="a" host="localhost" port="6665" />
  <Robot name="scout" host="localhost" port="6666" />
</Robots>
<Behaviours>
  <Behaviour name="turn">
    <Conditions>
      <Condition type="sonar">
        <Constraint value="SONAR_DIRECTION_ALL" />
        <Constraint value="SONAR_MIN_RANGE_SMALLER_THAN" />
        <Constraint value="0.6" />
      </Condition>
    </Conditions>
    <Calls>
      <Call behaviour="move"><Argument value="0.0" /><Argument value="60" /></Call>
    </Calls>
  </Behaviour>
  <Behaviour name="wander">
    <Conditions>
      <Condition type="sonar">
        <Constraint value="SONAR_DIRECTION_ALL" />
        <Constraint value="SONAR_MIN_RANGE_GREATER_THAN" />
        <Constraint value="0.6" />
      </Condition>
    </Conditions>
    <Calls>
      <Call behaviour="move"><Argument value="0.3" /><Argument value="0" /></Call>
    </Calls>
  </Behaviour>
</Behaviours>
</bbl>
