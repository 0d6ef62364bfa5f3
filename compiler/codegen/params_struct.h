#pragma once
/// @file
/// The `struct Params` of a generated class: every parameter of the model
/// with its default (SI), unit and declared range as a comment.

#include <string>

#include "ir/graph.h"

namespace bondc::codegen {

/// The struct's text, indented for a class member ("  struct Params {...};").
std::string params_struct(const ir::Graph& graph);

}  // namespace bondc::codegen
