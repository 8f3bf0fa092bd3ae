// What a summary of a hazard analysis states in numbers: the wetted area of
// each class of each convention (from the maps), and the envelopes and
// classes at points of interest (maxima over every instant, as the maps).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "post/column_fields.hpp"
#include "post/hazard_maps.hpp"

namespace damsph {

/// The area of the cells that a convention puts in one class.
struct ClassArea {
  std::string scheme;  // "resba", "clausen_clark", "arr2019", "defra", "swiss"; "wetted" for all wet cells
  std::string name;    // the class's name ("V30", "partial damage", "H4", "danger for all"); "any"
  int code = 0;        // its code in hazard_envelope.csv and the GeoTIFF band (RESBA: the loss %)
  std::size_t cells = 0;
  double area_model = 0;      // m2: cells x cell^2
  double area_prototype = 0;  // m2: area_model x L^2
};

/// Every class of every convention, in the order of the conventions and of
/// their classes, including classes no cell has (area 0), then the row
/// "wetted" / "any": every cell ever wet. Cells never wet are in no class, so
/// each convention's areas add up to the wetted area.
std::vector<ClassArea> class_areas(const HazardEnvelope::Maps& maps, const FroudeScale& scale);

/// The envelopes at points, with the semantics of the maps (MapEnvelope,
/// HazardEnvelope): max depth over all instants, max speed, u*y and Defra HR
/// over the instants at which the point is wet (depth > wet_depth), the
/// first wet instant, and the classes of those maxima. The points are
/// accumulated as a one-row raster whose cells are the points, by the code
/// that accumulates the maps.
class PointEnvelope {
 public:
  PointEnvelope(std::vector<std::array<double, 2>> points, double wet_depth,
                const HazardSettings& settings);
  /// One instant, in increasing time: samples every point.
  void add(double time, const ColumnSampler& sampler);

  struct Row {
    double x = 0, y = 0;  // model m
    bool wet = false;     // wet at some instant; if not, the values below are 0 / kMapNoData
    double max_depth = 0, max_speed = 0, max_unit_discharge = 0;  // model m, m/s, m2/s
    double arrival_time = kMapNoData;                             // model s
    HazardPoint prototype;  // prototype maxima (as the maps' bands) and classes; risk kMapNoData without a grade
    double arrival_time_prototype = kMapNoData;  // s
  };
  std::vector<Row> rows() const;

 private:
  std::vector<std::array<double, 2>> points_;
  HazardSettings settings_;
  HazardEnvelope envelope_;
};

}  // namespace damsph
