#pragma once
// A probe's ResultTable as a CSV file: a header of the column names, then one row per entry,
// every number round-trip exact. The probe's file and its Python arrays are one table, so they
// cannot disagree.
#include <string>

#include "../core/stages.hpp"

namespace polydem {

// Written atomically (atomic_file.hpp); throws std::invalid_argument when the columns differ in
// length, std::runtime_error naming the path when it cannot be written.
void write_table_csv(const std::string& path, const ResultTable& table);

}  // namespace polydem
