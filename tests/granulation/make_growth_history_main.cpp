// Writes the constructed growth history (growth_history.hpp) for the granulate CLI test.
// Usage: make_growth_history FILE [--no-droplets]
#include <cstdio>
#include <string>

#include "growth_history.hpp"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: make_growth_history FILE [--no-droplets]\n");
    return 2;
  }
  sfb::test::write_growth_history(argv[1], !(argc > 2 && std::string(argv[2]) == "--no-droplets"));
  return 0;
}
