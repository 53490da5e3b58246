// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// Reading semantic maps from JSON text (maps stage): the DESIGN §3 format
/// (`{"name", "landmarks": {key: {attr: value}}, "graph": {"start", "nodes", "edges"}}`) and
/// plain Lang2LTL landmark databases (`{key: {tag: value}}`). Entry point:
/// `parse_semantic_map`; errors name the line and column and the field path
/// (`graph.edges[3][1]`).

#include <cstddef>
#include <string_view>

#include "lang2ltl/core/error.hh"
#include "lang2ltl/maps/semantic_map.hh"

namespace lang2ltl::maps {

struct map_parse_options {
  /// A landmark that no graph node carries is an error when the map has a graph (the usual
  /// cause is a typo in a node's "landmark"); when false it is a warning in
  /// semantic_map::warnings(). Landmark databases without a graph never report it.
  bool unplaced_landmark_is_error = true;
  /// Stop collecting errors after this many.
  std::size_t max_errors = 20;
};

/// Parses a map. A document is read as a DESIGN §3 map when its top level has `landmarks`
/// and also `name` or `graph` (or nothing else); otherwise every top-level member is a
/// landmark. Key order is kept (it decides collision suffixes). Unknown members are ignored.
/// Graph details (`start`, `nodes` and `edges` are required in a graph): node `"landmark"` is a
/// landmark key (or `"landmarks"`, a list of keys); `"xy"` is optional, two numbers; an edge
/// is `[from, to]` or `{"from", "to", "directed"}`; `graph.directed: true` makes every edge
/// one-way unless the edge says otherwise. Errors: invalid UTF-8, JSON syntax, missing or
/// mistyped fields, unknown node in an edge or as start, duplicate node ids, duplicate keys,
/// unknown landmark on a node, non-object attributes, an unplaced landmark (see options).
/// Diagnostics carry `line` (1-based) and `begin`/`end` as byte columns within that line.
parsed<semantic_map> parse_semantic_map(std::string_view json_text,
                                        const map_parse_options& options = {});

}  // namespace lang2ltl::maps
