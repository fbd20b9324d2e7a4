#include "harness/cli/cli.hpp"

int main(int argc, char** argv) {
    return glassay::cli::main(argc, argv);
}
