#pragma once
/// @file
/// Decoding an LCM message from the network without trusting it: the generated decoders throw
/// (std::length_error, std::bad_alloc) on a negative or absurd count, which would end the process.

#include <cstddef>
#include <cstdint>

namespace iq_lcm {

/// Decodes `size` bytes into `msg`. False on a short, corrupt or hash-mismatched buffer; never throws.
template <typename T>
bool SafeDecode(const void* data, std::size_t size, T& msg) {
  if (size > static_cast<std::size_t>(INT32_MAX)) return false;
  try {
    return msg.decode(data, 0, static_cast<int>(size)) >= 0;
  } catch (...) {
    return false;
  }
}

}  // namespace iq_lcm
