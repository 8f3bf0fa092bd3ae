// GenCase's particles on 200 random one-object cases (tests/data/gencase/,
// measured with the closed GenCase v5.0 binary: the oracle). Every row is
// rebuilt with damsph's builder and must give GenCase's particle count and
// its first and last node on each axis; the rows that differ are listed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "case/case_reader.hpp"
#include "case/particle_builder.hpp"

namespace damsph {
namespace {

const std::string table = std::string(DAMSPH_SOURCE_DIR) + "/tests/data/gencase/gencase-v5.0-random-objects.csv";

struct Row {
  int line = 0;
  std::string id, counted, commands;
  double dp = 0, pointmin[3] = {0, 0, 0};
  std::size_t count = 0;
  double first[3] = {0, 0, 0}, last[3] = {0, 0, 0};
};

/// The fields of one CSV line (quoted fields with "" for a quote).
std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        fields.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

std::vector<Row> read_table() {
  std::ifstream in(table);
  std::vector<Row> rows;
  std::string line;
  bool header = true;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {  // case,counted,dp,pointmin_x,..,commands,count,x_first,x_last,...
      header = false;
      continue;
    }
    const std::vector<std::string> f = split_csv(line);
    if (f.size() != 14) {
      ADD_FAILURE() << table << ":" << number << ": " << f.size() << " fields, expected 14";
      continue;
    }
    Row row;
    row.line = number;
    row.id = f[0];
    row.counted = f[1];
    row.dp = std::stod(f[2]);
    for (int d = 0; d < 3; ++d) row.pointmin[d] = std::stod(f[3 + d]);
    row.commands = f[6];
    row.count = std::stoul(f[7]);
    for (int d = 0; d < 3; ++d) {
      row.first[d] = std::stod(f[8 + 2 * d]);
      row.last[d] = std::stod(f[9 + 2 * d]);
    }
    rows.push_back(row);
  }
  return rows;
}

/// The case as the table's header describes it.
std::string case_xml(const Row& row) {
  std::ostringstream xml;
  xml.precision(17);
  xml << "<case><casedef><constantsdef><gravity x=\"0\" y=\"0\" z=\"-9.81\"/><rhop0 value=\"1000\"/>"
         "<hswl value=\"0\" auto=\"true\"/><gamma value=\"7\"/><speedsystem value=\"0\" auto=\"true\"/>"
         "<coefsound value=\"20\"/><speedsound value=\"0\" auto=\"true\"/><coefh value=\"1.0\"/>"
         "<cflnumber value=\"0.2\"/></constantsdef><geometry><definition dp=\""
      << row.dp << "\"><pointmin x=\"" << row.pointmin[0] << "\" y=\"" << row.pointmin[1] << "\" z=\""
      << row.pointmin[2] << "\"/><pointmax x=\"1.5\" y=\"1.5\" z=\"1.5\"/></definition><commands><mainlist>"
      << row.commands
      << "</mainlist></commands></geometry></casedef><execution><parameters>"
         "<parameter key=\"TimeMax\" value=\"1\"/><parameter key=\"TimeOut\" value=\"0.1\"/>"
         "</parameters></execution></case>";
  return xml.str();
}

TEST(CaseGenCaseOracle, EveryRandomObjectMatchesGenCase) {
  const std::vector<Row> rows = read_table();
  ASSERT_EQ(rows.size(), 200u) << table;
  // The table's coordinates are GenCase's float32 positions rounded to
  // 0.1 mm: a node matches within half of that plus float32's rounding
  // (1e-7 m here), far below the smallest dp / 2 = 2.5 mm, so a node off
  // by one is always caught.
  constexpr double coordinate_tolerance = 0.6e-4;
  std::vector<std::string> differ;
  for (const Row& row : rows) {
    const InitialParticles particles = build_particles(read_case_text(case_xml(row), table + " case " + row.id));
    const bool fluid = row.counted == "fluid";
    std::size_t count = 0;
    double first[3] = {1e30, 1e30, 1e30}, last[3] = {-1e30, -1e30, -1e30};
    for (std::size_t i = 0; i < particles.size(); ++i) {
      if ((particles.kind[i] == ParticleKind::Fluid) != fluid) continue;
      ++count;
      for (int d = 0; d < 3; ++d) {
        first[d] = std::min(first[d], particles.position[i][d]);
        last[d] = std::max(last[d], particles.position[i][d]);
      }
    }
    std::ostringstream why;
    if (count != row.count) why << " count " << count << " (GenCase " << row.count << ")";
    for (int d = 0; d < 3 && count > 0; ++d) {
      if (std::fabs(first[d] - row.first[d]) > coordinate_tolerance ||
          std::fabs(last[d] - row.last[d]) > coordinate_tolerance) {
        why << " " << "xyz"[d] << " " << first[d] << ".." << last[d] << " (GenCase " << row.first[d] << ".."
            << row.last[d] << ")";
      }
    }
    if (!why.str().empty()) differ.push_back("case " + row.id + " (line " + std::to_string(row.line) + ", " +
                                             row.counted + "):" + why.str());
  }
  std::ostringstream list;
  for (const std::string& d : differ) list << "\n  " << d;
  EXPECT_TRUE(differ.empty()) << differ.size() << " of " << rows.size() << " rows differ from GenCase:" << list.str();
}

}  // namespace
}  // namespace damsph
