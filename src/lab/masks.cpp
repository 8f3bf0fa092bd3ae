#include "lab/masks.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace damsph::lab {

std::vector<MaskPolygon> read_masks(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the masks file");
  std::vector<MaskPolygon> out;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    std::istringstream s(line);
    std::string kind;
    if (!(s >> kind)) continue;
    const std::string where = path + ":" + std::to_string(number) + ": ";
    if (kind != "pixel" && kind != "world")
      throw std::runtime_error(where + "a polygon starts with 'pixel' or 'world', not '" + kind + "'");
    MaskPolygon p;
    p.world = kind == "world";
    p.line = number;
    std::vector<double> v;
    std::string word;
    while (s >> word) {
      try {
        std::size_t used = 0;
        v.push_back(std::stod(word, &used));
        if (used != word.size()) throw std::invalid_argument(word);
      } catch (const std::exception&) {
        throw std::runtime_error(where + "'" + word + "' is not a number");
      }
    }
    if (v.size() % 2 != 0) throw std::runtime_error(where + "odd number of coordinates (x y pairs expected)");
    if (v.size() < 6) throw std::runtime_error(where + "a polygon needs at least three vertices");
    for (std::size_t k = 0; k < v.size(); k += 2) p.points.push_back({v[k], v[k + 1]});
    out.push_back(p);
  }
  return out;
}

}  // namespace damsph::lab
