#pragma once

// Expected canonical texts of examples/avoid/avoid.xml and of its edits, shared by the widget tests.

#include <QString>

#include <initializer_list>

namespace avoidtexts {

// Canonical text of examples/avoid/avoid.xml (toXml() keeps its comment).
inline const QString kAvoidBehavioursHead = QStringLiteral(R"(<?xml version="1.0" encoding="UTF-8"?>
<!-- The thesis's basic example (section 4.9): avoid walls with the front sonars, else wander. -->
<bbl>
  <Robots>
    <Robot name="robot1" host="localhost" port="6665"/>
  </Robots>
  <Behaviours>
)");

inline const QString kAvoidLeft = QStringLiteral(R"(    <Behaviour name="avoid_left">
      <Conditions>
        <Condition type="sonar">
          <Constraint value="SONAR_DIRECTION_NW"/>
          <Constraint value="SONAR_MIN_RANGE_SMALLER_THAN"/>
          <Constraint value="VAR_AVOID_SONAR_MIN"/>
        </Condition>
      </Conditions>
      <Calls>
        <Call behaviour="move">
          <Argument value="VAR_AVOID_LEFT_MOVE_SPEED"/>
          <Argument value="VAR_AVOID_LEFT_MOVE_ANGLE"/>
        </Call>
      </Calls>
    </Behaviour>
)");

// avoid_left after "add condition motor" (default constraint MOTOR_STALLED).
inline const QString kAvoidLeftWithMotor = QStringLiteral(R"(    <Behaviour name="avoid_left">
      <Conditions>
        <Condition type="sonar">
          <Constraint value="SONAR_DIRECTION_NW"/>
          <Constraint value="SONAR_MIN_RANGE_SMALLER_THAN"/>
          <Constraint value="VAR_AVOID_SONAR_MIN"/>
        </Condition>
        <Condition type="motor">
          <Constraint value="MOTOR_STALLED"/>
        </Condition>
      </Conditions>
      <Calls>
        <Call behaviour="move">
          <Argument value="VAR_AVOID_LEFT_MOVE_SPEED"/>
          <Argument value="VAR_AVOID_LEFT_MOVE_ANGLE"/>
        </Call>
      </Calls>
    </Behaviour>
)");

inline const QString kAvoidRight = QStringLiteral(R"(    <Behaviour name="avoid_right">
      <Conditions>
        <Condition type="sonar">
          <Constraint value="SONAR_DIRECTION_NE"/>
          <Constraint value="SONAR_MIN_RANGE_SMALLER_THAN"/>
          <Constraint value="VAR_AVOID_SONAR_MIN"/>
        </Condition>
      </Conditions>
      <Calls>
        <Call behaviour="move">
          <Argument value="VAR_AVOID_RIGHT_MOVE_SPEED"/>
          <Argument value="VAR_AVOID_RIGHT_MOVE_ANGLE"/>
        </Call>
      </Calls>
    </Behaviour>
)");

inline const QString kWander = QStringLiteral(R"(    <Behaviour name="wander">
      <Conditions>
        <Condition type="sonar">
          <Constraint value="SONAR_DIRECTION_FRONT"/>
          <Constraint value="SONAR_MIN_RANGE_GREATER_THAN"/>
          <Constraint value="VAR_AVOID_SONAR_MIN"/>
        </Condition>
      </Conditions>
      <Calls>
        <Call behaviour="move">
          <Argument value="1.0"/>
          <Argument value="0.0"/>
        </Call>
      </Calls>
    </Behaviour>
)");

inline const QString kTail = QStringLiteral("  </Behaviours>\n</bbl>\n");

/// The whole canonical document with the given behaviours in order.
inline QString document(std::initializer_list<QString> behaviours)
{
    QString text = kAvoidBehavioursHead;
    for (const QString& b : behaviours)
        text += b;
    return text + kTail;
}

} // namespace avoidtexts
