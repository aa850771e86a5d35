#pragma once
// Typed errors thrown by the libraries; only main() catches, prints and exits non-zero.
#include <stdexcept>
#include <string>

namespace mlpgr {

/// Bad user input: a dictionary entry, a missing file, an impossible geometry.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The numerics failed: NaN, particles leaving the domain, singular or non-converged solve.
class NumericalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Reading or writing a file failed.
class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace mlpgr
