// Issue 26: a DualSPHysics user's case file never ends in a crash-like
// error. A second <definition> is an error; a negative box size is a
// warning; UTF-16 and UTF-8 files with a byte-order mark read as UTF-8 ones do.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <string>

#include "case/case_reader.hpp"
#include "case/particle_builder.hpp"
#include "case/settings_resolver.hpp"
#include "cli_support.hpp"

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

int line_of(const std::string& text, const std::string& part) {
  const auto at = text.find(part);
  EXPECT_NE(at, std::string::npos) << part;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

/// The CaseError of reading and building, "" if none.
std::string build_error(const std::string& text) {
  try {
    CaseSpec spec = read_case_text(text, "big.xml");
    build_particles(spec, &spec.warnings);
  } catch (const CaseError& error) {
    return error.what();
  }
  return "";
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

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
