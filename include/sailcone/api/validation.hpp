// sailcone façade — is_valid() for every options struct: its validate() without the throw.
#pragma once

#include <stdexcept>
#include <string>

namespace sailcone::detail {

/// True when `check()` does not throw std::invalid_argument; else false, with the message.
template <class Check>
bool valid_by(const Check& check, std::string* error) {
  try {
    check();
    return true;
  } catch (const std::invalid_argument& e) {
    if (error) *error = e.what();
    return false;
  }
}

}  // namespace sailcone::detail
