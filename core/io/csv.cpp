#include "core/io/csv.h"

#include <algorithm>
#include <fstream>

namespace hexafly {

std::vector<std::string> splitCsvLine(const std::string& line) {
    std::vector<std::string> out(1);
    bool quoted = false;
    for (char c : line) {
        if (c == '"')
            quoted = !quoted;
        else if (c == ',' && !quoted)
            out.emplace_back();
        else
            out.back() += c;
    }
    return out;
}

int CsvTable::column(const std::string& name) const {
    const auto it = std::find(header.begin(), header.end(), name);
    return it == header.end() ? -1 : int(it - header.begin());
}

CsvTable readCsvTable(const std::filesystem::path& file) {
    CsvTable t;
    std::ifstream in(file);
    std::string line;
    if (std::getline(in, line))
        t.header = splitCsvLine(line);
    while (std::getline(in, line))
        t.rows.push_back(splitCsvLine(line));
    return t;
}

}  // namespace hexafly
