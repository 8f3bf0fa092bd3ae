// Issue 26: a DualSPHysics user's case file never ends in a crash-like
// error. Cases too large for the memory or for the disk are refused before
// anything is allocated or written, with the figures; a second <definition>
// is an error; a negative box size is a warning; UTF-16 and UTF-8 files with
// a byte-order mark read as UTF-8 ones do.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "app/resource_check.hpp"
#include "case/case_reader.hpp"
#include "case/memory_check.hpp"
#include "case/particle_builder.hpp"
#include "case/settings_resolver.hpp"
#include "cli_support.hpp"
#include "case_text_support.hpp"

namespace damsph {
namespace {

using testing_support::fresh_directory;
using testing_support::run_damsph;
using testing_support::write_text;

// A 2D case, one element a line (tests find lines by text).
std::string case_text(const std::string& dp = "0.02", const std::string& fluid_size = "x=\"0.4\" y=\"0\" z=\"0.3\"",
                      const std::string& more_geometry = "", const std::string& more_commands = "") {
  return R"(<?xml version="1.0" encoding="UTF-8"?>
<case>
<casedef>
<constantsdef>
<gravity x="0" y="0" z="-9.81"/>
<coefsound value="20"/>
</constantsdef>
<geometry>
<definition dp=")" + dp + R"(">
<pointmin x="-0.05" y="0" z="-0.05"/>
<pointmax x="1" y="0" z="1"/>
</definition>
)" + more_geometry + R"(<commands><mainlist>
<setmkfluid mk="0"/>
<drawbox><boxfill>solid</boxfill><point x="0" y="0" z="0"/>
<size )" + fluid_size + R"(/></drawbox>
<setmkbound mk="0"/>
<drawbox><boxfill>bottom | left | right</boxfill><point x="0" y="0" z="0"/><size x="0.8" y="0" z="0.5"/></drawbox>
)" + more_commands + R"(</mainlist></commands>
</geometry>
</casedef>
<execution><parameters>
<parameter key="TimeMax" value="0.01"/>
<parameter key="TimeOut" value="0.005"/>
</parameters></execution>
</case>
)";
}

using testing_support::line_of;

/// The CaseError of reading and building (with `need`), "" if none.
std::string build_error(const std::string& text, const MemoryNeed* need = nullptr) {
  try {
    CaseSpec spec = read_case_text(text, "big.xml");
    build_particles(spec, &spec.warnings, need);
  } catch (const CaseError& error) {
    return error.what();
  }
  return "";
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

/// Sets an environment variable for one scope.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::string& value) : name_(name) { ::setenv(name, value.c_str(), 1); }
  ~ScopedEnv() { ::unsetenv(name_); }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  const char* name_;
};

// ---- 1. particles that would not fit in memory ----------------------------

// The node ranges of case_text(dp 1e-5), one node wider on each side: the
// fluid box x 0..0.4, z 0..0.3 from pointmin -0.05 is nodes 5000..45000 and
// 5000..35000, so 40003 x 30003; the tank's bottom 80003 nodes, its sides 50003 each.
constexpr double estimate_at_10_microns = 40003.0 * 30003.0 + 80003.0 + 2 * 50003.0;

TEST(CaseInputErrors, EstimateAddsTheDrawnNodeRanges) {
  const CaseSpec spec = read_case_text(case_text("0.00001"), "big.xml");
  const ParticleEstimate e = estimate_particles(spec);
  EXPECT_DOUBLE_EQ(e.tight, estimate_at_10_microns);
  EXPECT_DOUBLE_EQ(e.loose, 0);
  EXPECT_FALSE(e.erases);
  EXPECT_DOUBLE_EQ(e.lattice_nodes, 105001.0 * 105001.0);
  // An upper bound of the true count at a coarse dp.
  CaseSpec coarse = read_case_text(case_text("0.02"), "small.xml");
  EXPECT_GE(estimate_particles(coarse).total(), static_cast<double>(build_particles(coarse).size()));
}

TEST(CaseInputErrors, TwoDimensionalDpOfTenMicronsIsRefusedBeforeAllocating) {
  const std::string text = case_text("0.00001");
  const CaseSpec spec = read_case_text(text, "big.xml");
  const MemoryNeed need = run_memory_need(spec, "mixed");
  const double bytes = estimate_at_10_microns * need.bytes_per_particle;
  if (available_memory_bytes() > bytes) GTEST_SKIP() << "this machine has " << bytes_text(bytes) << " free";
  const auto start = std::chrono::steady_clock::now();
  const std::string message = build_error(text, &need);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(seconds, 2.0) << "not refused before drawing";
  EXPECT_EQ(message.rfind("big.xml:" + std::to_string(line_of(text, "<definition")) + ": error: ", 0), 0u) << message;
  EXPECT_TRUE(has(message, "up to about 1.2e9 particles (an estimate")) << message;
  EXPECT_TRUE(has(message, "damsph run (2D, mixed precision) needs about " +
                               std::to_string(static_cast<int>(need.bytes_per_particle)) + " bytes per particle: " +
                               bytes_text(bytes) + " in all"))
      << message;
  EXPECT_TRUE(has(message, "GiB of memory available")) << message;
  EXPECT_TRUE(has(message, "raise dp")) << message;
  EXPECT_TRUE(has(message, "shrink pointmin..pointmax")) << message;
}

TEST(CaseInputErrors, TenMicronCaseFailsFastThroughTheProgram) {
  const std::string dir = fresh_directory("input-memory");
  const std::string text = case_text("0.00001");
  const std::string file = write_text(dir + "/case.xml", text);
  const double least = estimate_at_10_microns * build_memory_need(read_case_text(text, "case.xml")).bytes_per_particle;
  if (available_memory_bytes() > least) GTEST_SKIP() << "this machine has " << bytes_text(least) << " free";
  for (const std::string command : {"build", "run"}) {
    const auto start = std::chrono::steady_clock::now();
    const auto r = run_damsph(command + " " + file + " -o " + dir + "/out-" + command);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_LT(seconds, 10.0);
    EXPECT_TRUE(has(r.output, "case.xml:" + std::to_string(line_of(text, "<definition")) + ": error: the case could make "
                              "up to about 1.2e9 particles"))
        << r.output;
    EXPECT_TRUE(has(r.output, "damsph " + command + " (2D")) << r.output;
    EXPECT_TRUE(has(r.output, "of memory available")) << r.output;
    EXPECT_FALSE(has(r.output, "bad_alloc")) << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir + "/out-" + command)) << "nothing is created";
  }
}

TEST(CaseInputErrors, MemoryRefusalFiguresWithATestMemorySize) {
  // 2 MiB "available" (the test-only override); the estimate at dp 0.002:
  // the fluid box 203 x 153 nodes, the tank's bottom 403 and sides 253.
  const ScopedEnv memory("DAMSPH_TEST_AVAILABLE_MEMORY_BYTES", "2097152");
  const std::string text = case_text("0.002");
  const CaseSpec spec = read_case_text(text, "big.xml");
  const ParticleEstimate e = estimate_particles(spec);
  EXPECT_DOUBLE_EQ(e.tight, 203.0 * 153.0 + 403.0 + 2 * 253.0);
  const MemoryNeed need = run_memory_need(spec, "double");
  const std::string message = build_error(text, &need);
  EXPECT_EQ(message.rfind("big.xml:" + std::to_string(line_of(text, "<definition")) + ": error: ", 0), 0u) << message;
  EXPECT_TRUE(has(message, "up to about 31968 particles")) << message;
  EXPECT_TRUE(has(message, "damsph run (2D, double precision)")) << message;
  EXPECT_TRUE(has(message, bytes_text(e.tight * need.bytes_per_particle) + " in all, but this machine has 2 MiB of "
                                                                           "memory available"))
      << message;
  // dp = 0.002 (available / needed)^(1/2), a little more, to 3 digits.
  EXPECT_TRUE(has(message, "dp=\"0.00")) << message;
  // Twice as much memory as the figure: accepted.
  const ScopedEnv more("DAMSPH_TEST_AVAILABLE_MEMORY_BYTES",
                       std::to_string(static_cast<long long>(2 * e.tight * need.bytes_per_particle)));
  EXPECT_EQ(build_error(text, &need), "");
}

TEST(CaseInputErrors, ErasedCaseIsCountedOnceDrawn) {
  // A solid wall block hollowed out by setmkvoid: the estimate (before the
  // erasing) is far above the particles, so only the count can refuse it.
  const std::string hollow = "<setmkbound mk=\"1\"/>\n<drawbox><boxfill>solid</boxfill><point x=\"0\" y=\"0\" z=\"0.5\"/>"
                             "<size x=\"0.9\" y=\"0\" z=\"0.45\"/></drawbox>\n<setmkvoid/>\n<drawbox><boxfill>solid"
                             "</boxfill><point x=\"0.02\" y=\"0\" z=\"0.52\"/><size x=\"0.86\" y=\"0\" z=\"0.41\"/>"
                             "</drawbox>\n";
  const std::string text = case_text("0.005", "x=\"0.4\" y=\"0\" z=\"0.3\"", "", hollow);
  CaseSpec spec = read_case_text(text, "big.xml");
  const std::size_t count = build_particles(spec).size();
  const ParticleEstimate e = estimate_particles(spec);
  EXPECT_TRUE(e.erases);
  const MemoryNeed need = run_memory_need(spec, "mixed");
  const MemoryNeed builder = builder_memory(spec);
  const double available = static_cast<double>(count) * need.bytes_per_particle - 1;
  ASSERT_LT(e.tight_total() * builder.bytes_per_particle, available) << "the drawing itself must fit";
  const ScopedEnv memory("DAMSPH_TEST_AVAILABLE_MEMORY_BYTES", std::to_string(static_cast<long long>(available)));
  const std::string message = build_error(text, &need);
  EXPECT_EQ(message.rfind("big.xml:" + std::to_string(line_of(text, "<definition")) + ": error: the case makes " +
                              std::to_string(count) + " particles (counted once drawn), and damsph run (2D, mixed "
                                                      "precision) needs about ",
                          0),
            0u)
      << message;
  EXPECT_TRUE(has(message, "of memory available; raise dp")) << message;
}

TEST(CaseInputErrors, LooselyBoundedShapeStopsWhileDrawing) {
  // A disc: its estimate is its whole bounding square, so it is not refused
  // before drawing; the lattice's node limit stops it.
  const std::string disc = "<setmkbound mk=\"2\"/>\n<drawsphere radius=\"0.2\"><point x=\"0.5\" y=\"0\" z=\"0.7\"/>"
                           "</drawsphere>\n";
  const std::string text = case_text("0.01", "x=\"0.4\" y=\"0\" z=\"0.3\"", "", disc);
  const CaseSpec spec = read_case_text(text, "big.xml");
  const ParticleEstimate e = estimate_particles(spec);
  EXPECT_GT(e.loose, 0);
  const MemoryNeed builder = builder_memory(spec);
  // Room for the box and the tank's nodes (e.tight) and 100 nodes of the disc.
  const long long available = std::llround((e.tight + 100) * builder.bytes_per_particle);
  const ScopedEnv memory("DAMSPH_TEST_AVAILABLE_MEMORY_BYTES", std::to_string(available));
  const std::string message = build_error(text);
  const std::string limit =
      std::to_string(static_cast<long long>(static_cast<double>(available) / builder.bytes_per_particle) + 1);
  EXPECT_EQ(message.rfind("big.xml:" + std::to_string(line_of(text, "<definition")) +
                              ": error: drawing stopped at <drawsphere> (line " +
                              std::to_string(line_of(text, "<drawsphere")) + "): the lattice holds " + limit +
                              " particles already, and building the particles at about ",
                          0),
            0u)
      << message;
  EXPECT_TRUE(has(message, " bytes per node has used up the " + bytes_text(static_cast<double>(available)) +
                               " of memory available (the case's commands could make up to about "))
      << message;
}

TEST(CaseInputErrors, MoreParticlesThanIdsCanNumber) {
  // 3D: a solid box of 2 x 1 x 1 m at dp 0.5 mm, 1.6e10 nodes.
  std::string text = case_text("0.0005", "x=\"2\" y=\"1\" z=\"1\"");
  const std::string pointmax = "<pointmax x=\"1\" y=\"0\"";
  text.replace(text.find(pointmax), pointmax.size(), "<pointmax x=\"2\" y=\"1\"");
  const std::string message = build_error(text);
  EXPECT_EQ(message.rfind("big.xml:" + std::to_string(line_of(text, "<definition")) + ": error: the case could make "
                                                                                      "up to about 1.6e10 particles",
                          0),
            0u)
      << message;
  EXPECT_TRUE(has(message, "more than the 4.29e9 that damsph can number (its particle ids are 32-bit)")) << message;
}

TEST(CaseInputErrors, LatticeTooLargeToIndexIsRefusedFirst) {
  std::string text = case_text("0.0000001", "x=\"0.4\" y=\"0.4\" z=\"0.3\"");
  const std::string pointmax = "<pointmax x=\"1\" y=\"0\"";
  text.replace(text.find(pointmax), pointmax.size(), "<pointmax x=\"1\" y=\"1\"");
  const std::string message = build_error(text);
  EXPECT_EQ(message.rfind("big.xml:" + std::to_string(line_of(text, "<definition")) + ": error: the definition holds "
                                                                                      "about ",
                          0),
            0u)
      << message;
  EXPECT_TRUE(has(message, "too many to index")) << message;
}

// ---- 2. outputs that would not fit on the disk ----------------------------

TEST(CaseInputErrors, OutputEstimateCountsTheSnapshotsAndBoundsTheFiles) {
  const std::string dir = fresh_directory("input-disk-estimate");
  const std::string file = write_text(dir + "/case.xml", case_text("0.02"));
  CaseSpec spec = read_case(file);
  const InitialParticles particles = build_particles(spec);
  const SolverSettings settings = resolve_settings(spec, particles);
  const OutputEstimate e = estimate_run_output(settings, particles.size(), 0, 0);
  EXPECT_DOUBLE_EQ(e.snapshots, 3);  // t = 0, 0.005 and 0.01
  const auto r = run_damsph("run " + file + " -o " + dir + "/out -q");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  double total = 0;
  int snapshots = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir + "/out")) {
    if (!entry.is_regular_file()) continue;
    const double size = static_cast<double>(entry.file_size());
    total += size;
    if (entry.path().extension() == ".h5" && entry.path().filename() != "checkpoint.h5") {
      ++snapshots;
      EXPECT_LE(size, e.snapshot_bytes) << entry.path();
    }
  }
  EXPECT_EQ(snapshots, 3);
  EXPECT_LE(static_cast<double>(std::filesystem::file_size(dir + "/out/checkpoint.h5")), e.checkpoint_bytes);
  EXPECT_LE(total, e.total);
  // Ends between output times: one more snapshot, at the end.
  SolverSettings longer = settings;
  longer.time_max = 0.012;
  EXPECT_DOUBLE_EQ(estimate_run_output(longer, particles.size(), 0, 0).snapshots, 4);
  EXPECT_DOUBLE_EQ(estimate_run_output(longer, particles.size(), 3, 0.01).snapshots, 1);
}

TEST(CaseInputErrors, RunWhoseOutputsWouldNotFitIsRefusedBeforeStarting) {
  const std::string dir = fresh_directory("input-disk-full");
  const std::string text = case_text("0.02");
  const std::string file = write_text(dir + "/case.xml", text);
  {
    // The test-only free-space figure: 1 MiB, less than the 3 snapshots and the checkpoint.
    const ScopedEnv full("DAMSPH_TEST_FREE_BYTES", "1048576");
    const auto r = run_damsph("run " + file + " -o " + dir + "/out -q");
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_EQ(r.output.rfind(file + ":" + std::to_string(line_of(text, "key=\"TimeOut\"")) +
                                 ": error: the run would write about ",
                             0),
              0u)
        << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << "one message: " << r.output;
    EXPECT_TRUE(has(r.output, " to " + dir + "/out: 3 snapshots (t = 0 when new, every TimeOut = 0.005 s up to "
                                              "TimeMax = 0.01 s, and the end) of up to "))
        << r.output;
    EXPECT_TRUE(has(r.output, " particles x 71 bytes), the checkpoint (")) << r.output;
    EXPECT_TRUE(has(r.output, "but the filesystem there has 1 MiB free; raise TimeOut, shorten TimeMax (or give "
                              "--tmax), raise dp, or choose a folder on another disk with -o"))
        << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir + "/out")) << "refused before the run folder is made";
  }
  {
    // Enough room: the same run goes ahead.
    const ScopedEnv plenty("DAMSPH_TEST_FREE_BYTES", "1e12");
    const auto r = run_damsph("run " + file + " -o " + dir + "/out -q");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_TRUE(std::filesystem::exists(dir + "/out/snapshots/part_0002.h5"));
  }
}

// ---- 3. a second <definition> -------------------------------------------

TEST(CaseInputErrors, SecondDefinitionIsAnErrorNamingTheFirst) {
  const std::string second = "<definition dp=\"0.01\">\n<pointmin x=\"0\" y=\"0\" z=\"0\"/>\n"
                             "<pointmax x=\"2\" y=\"0\" z=\"2\"/>\n</definition>\n";
  const std::string text = case_text("0.02", "x=\"0.4\" y=\"0\" z=\"0.3\"", second);
  const std::string message = build_error(text);
  const int first = line_of(text, "<definition");
  const int again = line_of(text, "<definition dp=\"0.01\"");
  ASSERT_GT(again, first);
  EXPECT_EQ(message, "big.xml:" + std::to_string(again) + ": error: a second <definition> (the first is at line " +
                         std::to_string(first) + "); a case has one lattice: keep one <definition> (or disable the "
                                                 "other as <_definition>)");
  // Disabled, it is skipped as DualSPHysics skips it.
  std::string disabled = text;
  disabled.replace(disabled.find("<definition dp=\"0.01\""), 11, "<_definition");
  disabled.replace(disabled.rfind("</definition>"), 13, "</_definition>");
  EXPECT_EQ(build_error(disabled), "");
}

// ---- 4. a negative box size ---------------------------------------------

TEST(CaseInputErrors, NegativeSizeWarnsWithTheBoxExtent) {
  // The fluid box drawn from its far corner: x 0.4 back to 0, z 0.3 down to 0.
  std::string text = case_text("0.02", "x=\"-0.4\" y=\"0\" z=\"-0.3\"");
  const std::string corner = "<point x=\"0\" y=\"0\" z=\"0\"/>\n<size x=\"-0.4\"";
  text.replace(text.find(corner), corner.size(), "<point x=\"0.4\" y=\"0\" z=\"0.3\"/>\n<size x=\"-0.4\"");
  CaseSpec spec = read_case_text(text, "neg.xml");
  const InitialParticles particles = build_particles(spec, &spec.warnings);
  ASSERT_EQ(spec.warnings.size(), 1u);
  const CaseWarning& w = spec.warnings[0];
  EXPECT_EQ(w.where.line, line_of(text, "<size x=\"-0.4\""));
  EXPECT_EQ(format_warning(w).rfind("neg.xml:" + std::to_string(w.where.line) + ": warning: <size> of <drawbox> is "
                                                                                "negative along x (-0.4), z (-0.3): "
                                                                                "damsph extends the box from <point> "
                                                                                "towards the negative side, so it spans "
                                                                                "x 0 to 0.4, y 0 to 0, z 0 to 0.3",
                                    0),
            0u)
      << format_warning(w);
  // The same particles as the box written from its low corner.
  CaseSpec plain = read_case_text(case_text("0.02"), "plain.xml");
  const InitialParticles expected = build_particles(plain);
  EXPECT_EQ(particles.position, expected.position);
  EXPECT_EQ(particles.mk, expected.mk);
  // damsph build prints it.
  const std::string dir = fresh_directory("input-negative");
  const std::string file = write_text(dir + "/neg.xml", text);
  const auto r = run_damsph("build " + file + " -o " + dir + "/out");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(has(r.output, "neg.xml:" + std::to_string(w.where.line) + ": warning: <size> of <drawbox> is negative "
                                                                         "along x (-0.4)"))
      << r.output;
}

// ---- 5. UTF-16 and byte-order marks --------------------------------------

/// UTF-8 text (1 to 3 byte sequences) as UTF-16 with a byte-order mark.
std::string utf16(const std::string& text, bool little) {
  std::string out = little ? "\xFF\xFE" : "\xFE\xFF";
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    std::uint32_t code = c;
    std::size_t length = 1;
    if (c >= 0xE0) {
      code = c & 0x0F;
      length = 3;
    } else if (c >= 0xC0) {
      code = c & 0x1F;
      length = 2;
    }
    for (std::size_t k = 1; k < length; ++k) code = (code << 6) | (static_cast<unsigned char>(text[i + k]) & 0x3F);
    i += length;
    const char low = static_cast<char>(code & 0xFF), high = static_cast<char>(code >> 8);
    out += little ? std::string{low, high} : std::string{high, low};
  }
  return out;
}

TEST(CaseInputErrors, Utf16AndByteOrderMarksReadAsUtf8) {
  // A comment with characters beyond ASCII (é, ñ, an em dash).
  std::string text = case_text("0.02");
  text.replace(text.find("<casedef>"), 9, "<!-- Presa en Espa\xC3\xB1" "a \xE2\x80\x94 caf\xC3\xA9 -->\n<casedef>");
  CaseSpec plain = read_case_text(text, "utf8.xml");
  const InitialParticles expected = build_particles(plain);
  const std::string dir = fresh_directory("input-utf16");
  for (const auto& [name, bytes] : {std::pair<std::string, std::string>{"utf16le.xml", utf16(text, true)},
                                    {"utf16be.xml", utf16(text, false)},
                                    {"utf8bom.xml", "\xEF\xBB\xBF" + text}}) {
    CaseSpec spec = read_case(write_text(dir + "/" + name, bytes));
    const InitialParticles particles = build_particles(spec);
    EXPECT_EQ(particles.position, expected.position) << name;
    EXPECT_EQ(particles.mk, expected.mk) << name;
    EXPECT_EQ(spec.xml_text, bytes) << name << ": the case is kept as given";
    EXPECT_EQ(spec.definition_where.line, plain.definition_where.line) << name;
  }
  // Errors give the lines of the file.
  std::string bad = text;
  bad.replace(bad.find("<size x=\"0.8\""), 13, "<size x=\"0.8q\"");
  for (const bool little : {true, false}) {
    try {
      read_case_text(utf16(bad, little), "bad16.xml");
      ADD_FAILURE() << "no error";
    } catch (const CaseError& error) {
      EXPECT_EQ(std::string(error.what()).rfind("bad16.xml:" + std::to_string(line_of(bad, "0.8q")) + ": error: ", 0), 0u)
          << error.what();
    }
  }
  // A truncated UTF-16 file.
  try {
    read_case_text(utf16(text, true) + "x", "cut.xml");
    ADD_FAILURE() << "no error";
  } catch (const CaseError& error) {
    EXPECT_TRUE(has(error.what(), "cut.xml:1: error: the file is in UTF-16 (little endian) but has an odd number of "
                                  "bytes"))
        << error.what();
  }
  // Through the program.
  const auto r = run_damsph("build " + dir + "/utf16le.xml -o " + dir + "/out");
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

}  // namespace
}  // namespace damsph
