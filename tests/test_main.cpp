// The unit tests' runner: doctest's implementation is in mc_doctest.
#include <doctest/doctest.h>

int main(int argc, char** argv) { return doctest::Context(argc, argv).run(); }
