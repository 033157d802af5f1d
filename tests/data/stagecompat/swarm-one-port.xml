<?xml version="1.0" encoding="UTF-8"?>
<bbl>
<Robots>
  <Robot name="position:4" host="localhost" port="6665" />
  <Robot name="first" host="localhost" port="6665" />
</Robots>
<Behaviours>
  <Behaviour name="spin">
    <Conditions>
      <Condition type="simulation">
        <Constraint value="SIM_TIME_GREATER_THAN" />
        <Constraint value="0" />
      </Condition>
    </Conditions>
    <Calls>
      <Call behaviour="move"><Argument value="0.1" /><Argument value="30" /></Call>
    </Calls>
  </Behaviour>
</Behaviours>
</bbl>
