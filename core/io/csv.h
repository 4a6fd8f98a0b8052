// Reading the CSV files hexafly writes (studies, landscapes, gaits): a line split into cells
// (fields with commas are double-quoted), and a whole file as a header and rows of text.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace hexafly {

std::vector<std::string> splitCsvLine(const std::string& line);

struct CsvTable {
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;
    /// The column's index, or -1.
    int column(const std::string& name) const;
};

/// The whole file; an empty table when it cannot be read.
CsvTable readCsvTable(const std::filesystem::path& file);

}  // namespace hexafly
