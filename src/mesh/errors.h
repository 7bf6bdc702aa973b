#pragma once
// The exception hierarchy of the geometry core (mesh, design, trajectory).
// Every error says what went wrong and where (file, byte offset or line, point index).
// The CLI and the window turn these into user messages in one place each.

#include <stdexcept>
#include <string>

namespace vp {

/// Base of every VeneerPrep core error.
class Error : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// The caller passed something the algorithm cannot work with (bad parameter, bad point).
class InvalidInputError : public Error {
  public:
    using Error::Error;
};

/// The mesh does not have the topology an algorithm needs (not closed, not manifold, ...).
class TopologyError : public Error {
  public:
    using Error::Error;
};

/// A numerical solve failed (singular system, no convergence).
class SolverError : public Error {
  public:
    using Error::Error;
};

/// The user cancelled a long operation through its progress callback.
class CancelledError : public Error {
  public:
    CancelledError() : Error("operation cancelled") {}
};

/// A file could not be read or written, or its content is malformed.
/// The message names the file and, where it applies, the byte offset or line.
class IoError : public Error {
  public:
    IoError(const std::string& path, const std::string& what)
        : Error(path + ": " + what), path_(path) {}
    const std::string& path() const { return path_; }

  private:
    std::string path_;
};

}  // namespace vp
