# Run after lcm-gen on one generated C++ header (-DHEADER=...): makes its decoder refuse, with -1,
# what the generated code does not check (lcm-gen 1.4):
#  - a string length <= 0: `len - 1` overflows for INT32_MIN (undefined behaviour; in practice
#    a copy of 2 GiB from a datagram of a few bytes) and is SIZE_MAX for 0 (std::length_error);
#  - an array count < 0, or larger than the bytes left (every element takes at least one byte):
#    `resize(count)` would throw, or allocate gigabytes for a count of 2^31 in a 40-byte datagram.
# A datagram from a faulty radio or from anyone on the network must not do either.
file(READ "${HEADER}" text)
string(REGEX REPLACE "if\\(([_A-Za-z0-9]+) > maxlen - pos\\) return -1;"
       "if(\\1 <= 0 || \\1 > maxlen - pos) return -1;" text "${text}")
string(REGEX REPLACE "([ ]*)this->([_A-Za-z0-9]+)\\.resize\\(this->([_A-Za-z0-9]+)\\);"
       "\\1if(this->\\3 < 0 || this->\\3 > maxlen - pos) return -1;\n\\1this->\\2.resize(this->\\3);" text "${text}")
if(text MATCHES "if\\([_A-Za-z0-9]+ > maxlen - pos\\)")
  message(FATAL_ERROR "${HEADER}: a string length check was not hardened")
endif()
file(WRITE "${HEADER}" "${text}")
