#pragma once
namespace glassay::cli {
// The whole command line: list, info, run, report (and the internal worker). Returns the exit code.
int main(int argc, char** argv);
}  // namespace glassay::cli
