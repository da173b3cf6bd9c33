#include "result_table_csv.hpp"

#include <stdexcept>

#include "atomic_file.hpp"

namespace polydem {

void write_table_csv(const std::string& path, const ResultTable& table) {
  if (table.names.size() != table.columns.size()) throw std::invalid_argument(path + ": a name for every column");
  const std::size_t rows = table.columns.empty() ? 0 : table.columns[0].size();
  for (const auto& column : table.columns)
    if (column.size() != rows) throw std::invalid_argument(path + ": columns of different lengths");
  write_file_atomically(path, [&](std::ostream& out) {
    for (std::size_t k = 0; k < table.names.size(); ++k) out << (k ? "," : "") << table.names[k];
    out << '\n';
    for (std::size_t r = 0; r < rows; ++r) {
      for (std::size_t k = 0; k < table.columns.size(); ++k) out << (k ? "," : "") << exact(table.columns[k][r]);
      out << '\n';
    }
  });
}

}  // namespace polydem
