// The errors app/ reports to the user. Bad input (a file, a scene, a value) is an InputError whose message already
// names the file and the problem; main prints it on one line and exits 1. Usage errors exit 2.
#pragma once

#include <stdexcept>
#include <string>

namespace app {

class InputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace app
