// libFuzzer target for the program parser and the JSON reader: any input gives a program or an
// error, never a crash or a hang; whatever parses prints and parses back to the same program.
#include <cstddef>
#include <cstdint>
#include <string>

#include "meo/core/program/parser.hpp"
#include "meo/core/program/printer.hpp"
#include "meo/core/program/program_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  auto p = meo::program::parse_program(text);
  if (p.ok()) {
    auto again = meo::program::parse_program(meo::program::print_program(*p));
    if (!again.ok() || !(*again == *p)) __builtin_trap();
    auto json = meo::program::program_from_json(meo::program::program_to_json(*p));
    if (!json.ok() || !(*json == *p)) __builtin_trap();
  }
  auto j = meo::program::program_from_json(text);
  if (j.ok()) {
    auto again = meo::program::parse_program(meo::program::print_program(*j));
    if (!again.ok() || !(*again == *j)) __builtin_trap();
  }
  return 0;
}
