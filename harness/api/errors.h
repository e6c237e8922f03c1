// The error every part of the harness throws for bad user input (a grid file, a key, a value, a flag, a missing
// database). It is part of the API (envs/ and methods/ may include it), so that no part needs the CLI header to
// report one. The CLI prints it as is and exits with code 2; nothing is written to the store.
#pragma once

#include <stdexcept>

namespace harness {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace harness
