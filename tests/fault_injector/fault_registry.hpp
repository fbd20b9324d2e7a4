#pragma once
// Every fault the injector knows, family by family. A family is a file faults_<family>.cpp that
// defines <family>_faults(); add its declaration here and its function to fault_registry.cpp.
#include <cstddef>
#include <span>

#include "fault.hpp"

namespace glassay::fault_injector {

std::span<const Fault> harness_faults();  // faults_harness.cpp: crashes, hangs, hostile strings

std::size_t known_fault_count();
const Fault& known_fault(std::size_t index);  // index < known_fault_count(), in registry order
const Fault* find_fault(const char* name, std::size_t length);

}  // namespace glassay::fault_injector
