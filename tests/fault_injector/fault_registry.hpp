#pragma once
// Every fault the injector knows, family by family. A family is a file faults_<family>.cpp that
// defines <family>_faults(); add its declaration here and its function to fault_registry.cpp.
#include <cstddef>
#include <span>

#include "fault.hpp"

namespace glassay::fault_injector {

std::span<const Fault> harness_faults();  // faults_harness.cpp: crashes, hangs, hostile strings
std::span<const Fault> cubemap_faults();  // faults_cubemap.cpp
std::span<const Fault> cubemap_shader_faults();  // faults_cubemap_shader.cpp: GLSL path only
std::span<const Fault> aniso_faults();           // faults_aniso.cpp
std::span<const Fault> aniso_quality_faults();   // faults_aniso_quality.cpp: quality only
std::span<const Fault> dot3_faults();            // faults_dot3.cpp
std::span<const Fault> dot3_shader_faults();     // faults_dot3_shader.cpp: GLSL path only
std::span<const Fault> stencil_faults();         // faults_stencil.cpp

std::size_t known_fault_count();
const Fault& known_fault(std::size_t index);  // index < known_fault_count(), in registry order
const Fault* find_fault(const char* name, std::size_t length);

}  // namespace glassay::fault_injector
