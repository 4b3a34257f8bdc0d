"""Box2D's unbound functions, for the inner loops of building and stepping worlds.

Unbound SWIG functions: calling them through ``map`` avoids a Python-level property lookup per
joint and per body in the inner loop (the bottleneck, not Box2D itself).
"""

import Box2D
from Box2D import _Box2D

BODY_ANGLE = _Box2D.b2Body___GetAngle
BODY_POSITION = _Box2D.b2Body___GetPosition
BODY_CENTER = _Box2D.b2Body___GetWorldCenter
BODY_VELOCITY = _Box2D.b2Body___GetLinearVelocity
BODY_OMEGA = _Box2D.b2Body___GetAngularVelocity
BODY_TORQUE = _Box2D.b2Body_ApplyTorque
VEC_X = _Box2D.b2Vec2_x_get
VEC_Y = _Box2D.b2Vec2_y_get
SET_SPEED = _Box2D.b2RevoluteJoint___SetMotorSpeed
STEP = _Box2D.b2World_Step
CREATE_BODY = _Box2D.b2World___CreateBody
CREATE_FIXTURE = _Box2D.b2Body___CreateFixture
CREATE_JOINT = _Box2D.b2World___CreateJoint
POLYGON_RADIUS = Box2D.b2_polygonRadius
