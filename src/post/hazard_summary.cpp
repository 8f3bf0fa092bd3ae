#include "post/hazard_summary.hpp"

#include <stdexcept>
#include <utility>

namespace damsph {
namespace {

struct Scheme {
  const char* name;
  const Raster HazardEnvelope::Maps::*band;
  std::vector<std::pair<int, std::string>> classes;  // code, name
};

std::vector<Scheme> schemes() {
  using M = HazardEnvelope::Maps;
  std::vector<Scheme> out{
      {"resba", &M::resba, {}},
      {"clausen_clark", &M::clausen_clark, {}},
      {"arr2019", &M::arr2019, {}},
      {"defra", &M::defra, {}},
      {"swiss", &M::swiss, {}}};
  for (ResbaClass c : {ResbaClass::V0, ResbaClass::V30, ResbaClass::V70, ResbaClass::V100})
    out[0].classes.push_back({static_cast<int>(c), resba_name(c)});
  for (ClausenClarkClass c : {ClausenClarkClass::Inundation, ClausenClarkClass::PartialDamage,
                               ClausenClarkClass::TotalDestruction})
    out[1].classes.push_back({static_cast<int>(c), clausen_clark_name(c)});
  for (int k = 1; k <= 6; ++k) out[2].classes.push_back({k, "H" + std::to_string(k)});
  for (int k = 1; k <= 4; ++k) out[3].classes.push_back({k, defra_class_name(k)});
  for (int k = 1; k <= 3; ++k) out[4].classes.push_back({k, swiss_intensity_name(k)});
  return out;
}

/// The settings of the points' raster: no exposure grade, since the maps
/// would look it up at the raster's cell centres (PointEnvelope::rows looks
/// it up at the points).
HazardSettings without_exposure(HazardSettings s) {
  s.has_exposure = false;
  s.zones.clear();
  return s;
}

GridSpec row_of(std::size_t points) {
  if (points == 0) throw std::invalid_argument("PointEnvelope: no points");
  GridSpec g;
  g.cell = 1;
  g.nx = static_cast<int>(points);
  g.ny = 1;
  return g;
}

}  // namespace

std::vector<ClassArea> class_areas(const HazardEnvelope::Maps& maps, const FroudeScale& scale) {
  const GridSpec& g = maps.arrival_time.grid;
  const double cell_area = g.cell * g.cell;
  const double prototype = scale.length * scale.length;
  auto area = [&](const std::string& scheme, const std::string& name, int code, std::size_t cells) {
    const double a = static_cast<double>(cells) * cell_area;
    return ClassArea{scheme, name, code, cells, a, a * prototype};
  };
  std::vector<ClassArea> out;
  for (const Scheme& s : schemes()) {
    const Raster& band = maps.*s.band;
    for (const auto& [code, name] : s.classes) {
      std::size_t cells = 0;
      for (double v : band.values)
        if (v != kMapNoData && static_cast<int>(v) == code) ++cells;
      out.push_back(area(s.name, name, code, cells));
    }
  }
  std::size_t wet = 0;
  for (double t : maps.arrival_time.values)
    if (t != kMapNoData) ++wet;
  out.push_back(area("wetted", "any", 0, wet));
  return out;
}

PointEnvelope::PointEnvelope(std::vector<std::array<double, 2>> points, double wet_depth,
                             const HazardSettings& settings)
    : points_(std::move(points)),
      settings_(settings),
      envelope_(row_of(points_.size()), wet_depth, without_exposure(settings)) {}

void PointEnvelope::add(double time, const ColumnSampler& sampler) {
  const GridSpec g = row_of(points_.size());
  ColumnFields f{Raster(g), Raster(g), Raster(g), Raster(g), Raster(g)};
  for (std::size_t k = 0; k < points_.size(); ++k) {
    const ColumnValue v = sampler.at(points_[k][0], points_[k][1]);
    f.depth.values[k] = v.depth;
    f.velocity_x.values[k] = v.velocity_x;
    f.velocity_y.values[k] = v.velocity_y;
    f.speed.values[k] = v.speed();
    f.unit_discharge.values[k] = v.unit_discharge();
  }
  envelope_.add(time, f);
}

std::vector<PointEnvelope::Row> PointEnvelope::rows() const {
  const MapEnvelope& e = envelope_.envelope();
  const HazardEnvelope::Maps m = envelope_.maps();
  std::vector<Row> out;
  for (std::size_t k = 0; k < points_.size(); ++k) {
    Row r;
    r.x = points_[k][0];
    r.y = points_[k][1];
    r.max_depth = e.max_depth.values[k];
    r.wet = e.arrival_time.values[k] != kMapNoData;
    if (r.wet) {
      r.max_speed = e.max_speed.values[k];
      r.max_unit_discharge = e.max_unit_discharge.values[k];
      r.arrival_time = e.arrival_time.values[k];
      r.arrival_time_prototype = m.arrival_time.values[k];
      HazardPoint& p = r.prototype;
      p.depth = m.depth.values[k];
      p.speed = m.speed.values[k];
      p.unit_discharge = m.unit_discharge.values[k];
      p.hazard_rating = m.hazard_rating.values[k];
      p.resba = static_cast<ResbaClass>(static_cast<int>(m.resba.values[k]));
      p.clausen_clark = static_cast<ClausenClarkClass>(static_cast<int>(m.clausen_clark.values[k]));
      p.arr2019 = static_cast<int>(m.arr2019.values[k]);
      p.defra = static_cast<int>(m.defra.values[k]);
      p.swiss = static_cast<int>(m.swiss.values[k]);
      if (const auto grade = exposure_at(settings_, r.x, r.y))
        p.risk = risk_index(p.resba, *grade, settings_.probability);
    }
    out.push_back(r);
  }
  return out;
}

}  // namespace damsph
