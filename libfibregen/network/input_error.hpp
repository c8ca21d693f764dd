#pragma once
// The one exception type for bad user input, shared by every library and tool. Its message
// names the file, the place in it (JSON path, line, element id) and what was expected,
// e.g. "net.json: segments[41][2]: stiffness must be > 0, got -3". Tools turn it into
// exit code 1; libraries never call exit().

#include <stdexcept>
#include <string>

namespace fg {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace fg
