#pragma once
// A CSV file with a header row, read whole: the rows as text fields, found by column name; a
// bad file is refused naming path:line and the column.
#include <string>
#include <vector>

namespace trot::tools {

struct CsvTable {
  std::string path;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;

  int column(const std::string& name) const;  // throws when there is none
  double number(std::size_t row, int col) const;
  const std::string& text(std::size_t row, int col) const { return rows[row][static_cast<std::size_t>(col)]; }
};

CsvTable readCsvTable(const std::string& path);

}  // namespace trot::tools
