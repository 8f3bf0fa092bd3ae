#include "post/raster_file.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>

#include <fmt/format.h>

#include "io/geotiff.hpp"
#include "io/io_error.hpp"
#include "post/map_envelope.hpp"
#include "post/text_lines.hpp"

namespace damsph {
namespace fs = std::filesystem;
namespace {

std::string without_unit(const std::string& name) {
  const auto bracket = name.find(" [");
  return bracket == std::string::npos ? name : name.substr(0, bracket);
}

std::vector<std::string> split_cells(const std::string& line) {
  std::vector<std::string> out(1);
  for (char c : line) {
    if (c == ',') out.emplace_back();
    else if (c != '\r') out.back() += c;
  }
  for (std::string& s : out) {
    const auto a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t");
    s = a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
  }
  return out;
}

bool multiple_of(double value, double cell) {
  const double q = value / cell;
  return std::abs(q - std::round(q)) <= 1e-6 * std::max(1.0, q);
}

// The lattice spacing of the sorted distinct values `v` (cell centres along
// one axis): the smallest gap between neighbours if every value lies on its
// lattice (rows may be missing), else the most frequent gap (a centre off
// the lattice makes odd gaps, and the check of every centre then names it);
// 0 for a single value.
double spacing_of(const std::vector<double>& v) {
  std::vector<std::pair<double, int>> gaps;  // gap, how often
  for (std::size_t k = 1; k < v.size(); ++k) {
    const double d = v[k] - v[k - 1];
    bool found = false;
    for (auto& g : gaps)
      if (std::abs(g.first - d) <= 1e-6 * std::max(g.first, d)) {
        ++g.second;
        found = true;
        break;
      }
    if (!found) gaps.emplace_back(d, 1);
  }
  if (gaps.empty()) return 0;
  double smallest = gaps.front().first, cell = 0;
  int most = 0;
  for (const auto& [gap, count] : gaps) {
    smallest = std::min(smallest, gap);
    if (count > most) {
      cell = gap;
      most = count;
    }
  }
  bool lattice = true;
  for (double x : v) lattice = lattice && multiple_of(x - v.front(), smallest);
  return lattice ? smallest : cell;
}

// Distinct values, merging those that differ by rounding (the centres are
// written to 12 significant digits).
std::vector<double> distinct(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  std::vector<double> out;
  for (double x : v) {
    const double tol = 1e-9 * std::max(1.0, std::abs(x));
    if (out.empty() || x - out.back() > tol) out.push_back(x);
  }
  return out;
}

// The rows of a map CSV: the header's names after x and y, each row's centre,
// values and line.
struct CsvRows {
  std::vector<std::string> names;
  std::vector<std::array<double, 2>> centres;
  std::vector<std::vector<double>> values;  // per column
  std::vector<int> line_of;
};

CsvRows parse_csv_rows(const std::string& path) {
  const std::string text = post_impl::read_text_file(path);
  CsvRows r;
  bool have_header = false;
  std::size_t at = 0;
  int number = 0;
  while (at < text.size()) {
    std::size_t end = text.find('\n', at);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(at, end - at);
    at = end + 1;
    ++number;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    const std::vector<std::string> cells = split_cells(line);
    if (!have_header) {
      if (cells.size() < 3 || cells[0] != "x [m]" || cells[1] != "y [m]")
        throw IoError(fmt::format("{}:{}: the header must start with 'x [m],y [m]' and name at least one map "
                                  "(the form damsph depth writes); it is '{}'",
                                  path, number, line));
      r.names.assign(cells.begin() + 2, cells.end());
      r.values.resize(r.names.size());
      have_header = true;
      continue;
    }
    if (cells.size() != r.names.size() + 2)
      throw IoError(fmt::format("{}:{}: {} cells; the header has {}", path, number, cells.size(), r.names.size() + 2));
    double v[2] = {0, 0};
    for (std::size_t c = 0; c < cells.size(); ++c) {
      char* stop = nullptr;
      const double x = std::strtod(cells[c].c_str(), &stop);
      if (cells[c].empty() || *stop != '\0')
        throw IoError(fmt::format("{}:{}: column {} is '{}', not a number", path, number, c + 1, cells[c]));
      if (c < 2) v[c] = x;
      else r.values[c - 2].push_back(x);
    }
    if (!std::isfinite(v[0]) || !std::isfinite(v[1]))
      throw IoError(fmt::format("{}:{}: the cell centre must be finite", path, number));
    r.centres.push_back({v[0], v[1]});
    r.line_of.push_back(number);
  }
  if (!have_header) throw IoError(fmt::format("{}: no header line: not a map of damsph", path));
  if (r.centres.empty()) throw IoError(fmt::format("{}: no cells", path));
  return r;
}

RasterFile read_csv_raster(const std::string& path) {
  const CsvRows rows = parse_csv_rows(path);
  RasterFile f;
  f.path = path;
  f.names = rows.names;
  std::vector<double> xs, ys;
  for (const auto& c : rows.centres) {
    xs.push_back(c[0]);
    ys.push_back(c[1]);
  }
  xs = distinct(xs);
  ys = distinct(ys);
  const double cx = spacing_of(xs), cy = spacing_of(ys);
  const double cell = cx > 0 && cy > 0 ? std::min(cx, cy) : cx > 0 ? cx : cy;
  if (cx > 0 && cy > 0 && !multiple_of(std::max(cx, cy), cell))
    throw IoError(fmt::format("{}: the cells are {} m apart in x but {} m in y; a map has square cells", path, cx, cy));
  if (!(cell > 0)) throw IoError(fmt::format("{}: one cell only; its size cannot be told", path));
  // To the 12 digits the centres are written with: 0.01, not 0.009999999999999998.
  auto rounded = [](double v) { return std::stod(fmt::format("{:.12g}", v)); };
  GridSpec& g = f.grid;
  g.cell = rounded(cell);
  g.x0 = rounded(xs.front() - 0.5 * cell);
  g.y0 = rounded(ys.front() - 0.5 * cell);
  g.nx = static_cast<int>(std::lround((xs.back() - xs.front()) / cell)) + 1;
  g.ny = static_cast<int>(std::lround((ys.back() - ys.front()) / cell)) + 1;
  if (g.size() > 200'000'000) throw IoError(fmt::format("{}: a grid of {} x {} cells is too large", path, g.nx, g.ny));
  for (std::size_t c = 0; c < f.names.size(); ++c) f.bands.emplace_back(g, kMapNoData);
  std::vector<char> seen(g.size(), 0);
  for (std::size_t k = 0; k < rows.centres.size(); ++k) {
    const auto& p = rows.centres[k];
    const double fx = (p[0] - xs.front()) / cell, fy = (p[1] - ys.front()) / cell;
    const long ix = std::lround(fx), iy = std::lround(fy);
    if (std::abs(fx - static_cast<double>(ix)) > 1e-6 || std::abs(fy - static_cast<double>(iy)) > 1e-6)
      throw IoError(fmt::format("{}:{}: the centre ({}, {}) is off the grid of {} m cells that the other rows make",
                                path, rows.line_of[k], p[0], p[1], g.cell));
    const std::size_t at = static_cast<std::size_t>(iy) * g.nx + static_cast<std::size_t>(ix);
    if (seen[at])
      throw IoError(fmt::format("{}:{}: the cell at ({}, {}) is given twice", path, rows.line_of[k], p[0], p[1]));
    seen[at] = 1;
    for (std::size_t c = 0; c < f.names.size(); ++c) f.bands[c].values[at] = rows.values[c][k];
  }
  return f;
}

RasterFile read_tif_raster(const std::string& path) {
  const GeoTiffContent t = read_geotiff(path);
  const auto& a = t.transform;
  if (a[2] != 0 || a[4] != 0 || !(a[1] > 0) || std::abs(a[1] + a[5]) > 1e-9 * a[1])
    throw IoError(fmt::format("{}: the grid is rotated or its cells are not square (geotransform {}, {}, {}, {}, {}, "
                              "{}); give a north-up map of square cells",
                              path, a[0], a[1], a[2], a[3], a[4], a[5]));
  RasterFile f;
  f.path = path;
  f.grid.x0 = a[0];
  f.grid.cell = a[1];
  f.grid.nx = t.nx;
  f.grid.ny = t.ny;
  f.grid.y0 = a[3] + t.ny * a[5];
  for (const GeoTiffBand& b : t.bands) {
    f.names.push_back(b.name);
    Raster r(f.grid);
    r.values = b.values;
    for (double& v : r.values)
      if ((t.has_nodata && v == t.nodata) || !std::isfinite(v)) v = kMapNoData;
    f.bands.push_back(std::move(r));
  }
  return f;
}

}  // namespace

const Raster& RasterFile::band(const std::string& name) const {
  for (std::size_t k = 0; k < names.size(); ++k)
    if (without_unit(names[k]) == name) return bands[k];
  std::string have;
  for (const std::string& n : names) have += (have.empty() ? "'" : ", '") + n + "'";
  throw IoError(fmt::format("{}: no map named '{}' (it has {})", path, name, have));
}

RasterFile read_raster_file(const std::string& path) {
  if (!fs::is_regular_file(path)) throw IoError(fmt::format("{}: no such map file", path));
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".csv") return read_csv_raster(path);
  if (ext == ".tif" || ext == ".tiff") return read_tif_raster(path);
  throw IoError(fmt::format("{}: a map is a .csv or a .tif (GeoTIFF) file", path));
}

std::vector<MapInstantFile> list_map_instants(const std::string& dir, const std::string& stem) {
  if (!fs::is_directory(dir)) throw IoError(fmt::format("{}: no such folder", dir));
  const fs::path folder = fs::is_directory(fs::path(dir) / "instants") ? fs::path(dir) / "instants" : fs::path(dir);
  std::map<int, std::string> csv, tif;
  const std::string pattern = stem + "_%d%n";
  for (const auto& e : fs::directory_iterator(folder)) {
    if (!e.is_regular_file()) continue;
    const std::string name = e.path().filename().string(), ext = e.path().extension().string();
    int number = 0, used = 0;
    if (std::sscanf(name.c_str(), pattern.c_str(), &number, &used) != 1 || number < 0) continue;
    if (name.substr(static_cast<std::size_t>(used)) != ext) continue;  // depth_0004.csv, not depth_0004b.csv
    if (ext == ".csv") csv[number] = e.path().string();
    else if (ext == ".tif" || ext == ".tiff") tif[number] = e.path().string();
  }
  for (const auto& [number, path] : tif) csv.emplace(number, path);  // a CSV wins over a GeoTIFF
  if (csv.empty())
    throw IoError(fmt::format("{}: no {}_NNNN.csv or .tif maps (the output of damsph depth or damsph lab depth?)",
                              folder.string(), stem));
  std::vector<MapInstantFile> out;
  for (const auto& [number, path] : csv) out.push_back({number, path});
  return out;
}

}  // namespace damsph
