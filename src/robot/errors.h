#pragma once
// The robot module's own exception hierarchy (it depends on nothing else of VeneerPrep).
// Every message says what failed and where: the command and its id, the port, the layer,
// pass and point index, the joint and its limit.

#include <stdexcept>
#include <string>

namespace vp::robot {

/// Base of every robot error.
class RobotError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// The other end broke the protocol: a malformed or wrongly sized reply, or a device that is
/// not a Dobot Magician in protocol mode (it answers with text, e.g. GRBL, or not at all).
class ProtocolError : public RobotError {
  public:
    using RobotError::RobotError;
};

/// The link failed: the port cannot be opened, a reply did not come within its deadline after
/// the bounded retries, or the connection was lost.
class LinkError : public RobotError {
  public:
    using RobotError::RobotError;
};

/// A move was refused before anything was sent: a point outside the workspace (which joint
/// limit), outside the job's allowed envelope, a bad speed, or a trajectory in the wrong frame.
class SafetyError : public RobotError {
  public:
    using RobotError::RobotError;
};

/// The robot raised an alarm (unreachable target, joint limit, lost step ...).
class AlarmError : public RobotError {
  public:
    using RobotError::RobotError;
};

/// A command refused because the emergency stop was requested: after a stop the driver
/// sends nothing but the stop sequence until it is re-armed (Magician::clearStopRequest).
class StoppedError : public RobotError {
  public:
    using RobotError::RobotError;
};

/// A trajectory file (TRAJ.json) cannot be read or is malformed; the message names the file
/// and the key, layer, pass or point.
class JobFileError : public RobotError {
  public:
    using RobotError::RobotError;
};

}  // namespace vp::robot
