// Locations come from pugixml's offset_debug() (the byte offset of an
// element in the parsed buffer), turned into a line by binary search in the
// offsets of the line starts of the same text. A file in UTF-16 (a byte-order
// mark, or "<" as its first 16-bit unit) is converted to UTF-8 here, before
// pugixml sees it, and a UTF-8 byte-order mark is dropped: pugixml's own
// conversion (encoding_auto) would give offsets in its converted buffer,
// which the line starts of the raw bytes do not match. The conversion keeps
// every line break, so lines are those of the file.
#include "case/impl/xml_source.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>
#include <stdexcept>

#include "case/impl/number_text.hpp"

namespace damsph::case_impl {

namespace {

void append_utf8(std::string& out, std::uint32_t code) {
  if (code < 0x80) {
    out += static_cast<char>(code);
  } else if (code < 0x800) {
    out += static_cast<char>(0xC0 | (code >> 6));
    out += static_cast<char>(0x80 | (code & 0x3F));
  } else if (code < 0x10000) {
    out += static_cast<char>(0xE0 | (code >> 12));
    out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (code & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (code >> 18));
    out += static_cast<char>(0x80 | ((code >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (code & 0x3F));
  }
}

/// The case text as UTF-8 without a byte-order mark: UTF-8 as it is (its
/// mark dropped), UTF-16 little or big endian (with a mark, or without one
/// when the first unit is '<', as pugixml detects it) converted.
std::string as_utf8(const std::string& file, const std::string& raw) {
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(raw[i]); };
  const std::size_t size = raw.size();
  if (size >= 3 && byte(0) == 0xEF && byte(1) == 0xBB && byte(2) == 0xBF) return raw.substr(3);
  if (size >= 4 && ((byte(0) == 0xFF && byte(1) == 0xFE && byte(2) == 0 && byte(3) == 0) ||
                    (byte(0) == 0 && byte(1) == 0 && byte(2) == 0xFE && byte(3) == 0xFF))) {
    throw CaseError({file, 1}, "the file is in UTF-32, which damsph does not read; save it as UTF-8 "
                               "(or UTF-16)");
  }
  bool little = false, big = false;
  std::size_t first = 0;
  if (size >= 2 && byte(0) == 0xFF && byte(1) == 0xFE) {
    little = true;
    first = 2;
  } else if (size >= 2 && byte(0) == 0xFE && byte(1) == 0xFF) {
    big = true;
    first = 2;
  } else if (size >= 2 && byte(0) == '<' && byte(1) == 0) {
    little = true;
  } else if (size >= 2 && byte(0) == 0 && byte(1) == '<') {
    big = true;
  }
  if (!little && !big) return raw;
  const char* name = little ? "UTF-16 (little endian)" : "UTF-16 (big endian)";
  if (size % 2 != 0) {
    throw CaseError({file, 1}, std::string("the file is in ") + name + " but has an odd number of bytes ("
                                   + std::to_string(size) + "), so it is cut short or not UTF-16; save it "
                                   "again as UTF-8 or UTF-16");
  }
  const auto unit = [&](std::size_t i) -> std::uint32_t {
    return little ? byte(i) | (static_cast<std::uint32_t>(byte(i + 1)) << 8)
                  : (static_cast<std::uint32_t>(byte(i)) << 8) | byte(i + 1);
  };
  std::string out;
  out.reserve(size / 2 + size / 8);
  int line = 1;
  for (std::size_t i = first; i < size; i += 2) {
    std::uint32_t code = unit(i);
    if (code >= 0xD800 && code <= 0xDBFF && i + 3 < size && unit(i + 2) >= 0xDC00 && unit(i + 2) <= 0xDFFF) {
      code = 0x10000 + ((code - 0xD800) << 10) + (unit(i + 2) - 0xDC00);
      i += 2;
    } else if (code >= 0xD800 && code <= 0xDFFF) {
      throw CaseError({file, line}, std::string("the file is in ") + name + ", but this line holds an "
                                        "unpaired surrogate (not a character); fix that character or "
                                        "save the file again as UTF-8");
    }
    if (code == '\n') ++line;
    append_utf8(out, code);
  }
  return out;
}

}  // namespace

XmlSource::XmlSource(std::string file, const std::string& raw) : file_(std::move(file)) {
  const std::string text = as_utf8(file_, raw);
  line_starts_.push_back(0);
  for (std::size_t i = 0; i < text.size(); ++i)
    if (text[i] == '\n') line_starts_.push_back(i + 1);
  const pugi::xml_parse_result result =
      document_.load_buffer(text.data(), text.size(), pugi::parse_default, pugi::encoding_utf8);
  if (!result) {
    std::string detail;
    if (result.status == pugi::status_end_element_mismatch) {
      // Name the closing tag found there (pugixml points at it).
      std::size_t at = static_cast<std::size_t>(result.offset);
      const std::size_t open = text.rfind("</", at);
      if (open != std::string::npos) {
        const std::size_t close = text.find('>', open);
        if (close != std::string::npos)
          detail = " (found " + text.substr(open, close - open + 1) +
                   ", which does not match the element opened last: check its spelling and "
                   "the nesting)";
      }
    }
    throw CaseError({file_, line_of_offset(result.offset)},
                    std::string("malformed XML: ") + result.description() + detail +
                        "; fix the XML syntax at or just before this line");
  }
  const pugi::xml_node top = document_.document_element();
  if (!top) throw CaseError({file_, 1}, "the file has no XML element; expected a <case> element");
  if (std::strcmp(top.name(), "case") != 0) {
    fail(top, std::string("the top element is <") + top.name() +
                  ">; a DualSPHysics case starts with <case>");
  }
}

int XmlSource::line_of_offset(std::ptrdiff_t offset) const {
  if (offset < 0) return 0;
  const auto after = std::upper_bound(line_starts_.begin(), line_starts_.end(),
                                      static_cast<std::size_t>(offset));
  return static_cast<int>(after - line_starts_.begin());
}

SourceLocation XmlSource::where(const pugi::xml_node& node) const {
  return {file_, line_of_offset(node.offset_debug())};
}

void XmlSource::fail(const pugi::xml_node& node, const std::string& what) const {
  throw CaseError(where(node), what);
}

void XmlSource::warn(std::vector<CaseWarning>& warnings, const pugi::xml_node& node,
                     const std::string& message) const {
  warnings.push_back({where(node), message});
}

std::vector<pugi::xml_node> XmlSource::elements(const pugi::xml_node& parent) {
  std::vector<pugi::xml_node> list;
  for (const pugi::xml_node& node : parent.children())
    if (node.type() == pugi::node_element && node.name()[0] != '_') list.push_back(node);
  return list;
}

pugi::xml_node XmlSource::child(const pugi::xml_node& parent, const char* name) {
  for (const pugi::xml_node& node : parent.children(name))
    if (node.type() == pugi::node_element) return node;
  return {};
}

pugi::xml_node XmlSource::required_child(const pugi::xml_node& parent, const char* name,
                                         const std::string& hint) const {
  const pugi::xml_node node = child(parent, name);
  if (!node) {
    fail(parent, std::string("<") + parent.name() + "> has no <" + name + "> element; " + hint);
  }
  return node;
}

namespace {
bool is_one_of(const pugi::xml_node& node, std::initializer_list<const char*> names) {
  return std::any_of(names.begin(), names.end(),
                     [&](const char* name) { return std::strcmp(name, node.name()) == 0; });
}
}  // namespace

void XmlSource::warn_unknown_children(std::vector<CaseWarning>& warnings,
                                      const pugi::xml_node& parent,
                                      std::initializer_list<const char*> known) const {
  for (const pugi::xml_node& node : elements(parent)) {
    if (!is_one_of(node, known)) {
      warn(warnings, node, std::string("element <") + node.name() + "> in <" + parent.name() +
                               "> is not supported and was ignored");
    }
  }
}

void XmlSource::reject_unknown_children(const pugi::xml_node& parent,
                                        std::initializer_list<const char*> known) const {
  for (const pugi::xml_node& node : elements(parent)) {
    if (!is_one_of(node, known)) {
      fail(node, std::string("<") + node.name() + "> in <" + parent.name() +
                     "> is not supported by damsph and would change the result; remove it (or "
                     "disable it as <_" + node.name() + ">)");
    }
  }
}

namespace {
std::string attribute_text(const pugi::xml_node& node, const char* attribute) {
  return std::string("attribute ") + attribute + " of <" + node.name() + ">";
}
}  // namespace

double XmlSource::number(const pugi::xml_node& node, const char* attribute) const {
  const pugi::xml_attribute value = node.attribute(attribute);
  if (!value) {
    fail(node, "missing " + attribute_text(node, attribute) + "; add " + attribute +
                   "=\"...\" with a number");
  }
  const std::string text = trimmed(value.value());
  if (!text.empty() && text[0] == '#') return expression(node, attribute_text(node, attribute), text.substr(1));
  const auto parsed = parse_number(text);
  if (!parsed) {
    fail(node, attribute_text(node, attribute) + " is \"" + text +
                   "\", expected a number; write a decimal number such as 0.5 or 1e-3 (or an "
                   "expression \"#...\")");
  }
  return *parsed;
}

double XmlSource::expression(const pugi::xml_node& node, const std::string& what, const std::string& text) const {
  try {
    return evaluate_expression(text, variables_);
  } catch (const std::invalid_argument& error) {
    fail(node, what + " is the expression \"" + text + "\", which cannot be evaluated: " + error.what());
  }
}

void XmlSource::define_variables(const pugi::xml_node& node) const {
  for (const pugi::xml_attribute& attribute : node.attributes()) {
    const std::string name = attribute.name();
    if (name == "comment" || name == "units_comment") continue;
    std::string text = trimmed(attribute.value());
    if (!text.empty() && text[0] == '#') text = text.substr(1);
    const auto plain = parse_number(text);
    set_variable(name, plain ? *plain : expression(node, "variable " + name + " of <" + node.name() + ">", text));
  }
}

double XmlSource::number_or(const pugi::xml_node& node, const char* attribute,
                            double fallback) const {
  return node.attribute(attribute) ? number(node, attribute) : fallback;
}

int XmlSource::integer(const pugi::xml_node& node, const char* attribute) const {
  const pugi::xml_attribute value = node.attribute(attribute);
  if (!value) {
    fail(node, "missing " + attribute_text(node, attribute) + "; add " + attribute +
                   "=\"...\" with a whole number");
  }
  const std::string text = trimmed(value.value());
  std::optional<long long> parsed;
  if (!text.empty() && text[0] == '#') {
    const double number = expression(node, attribute_text(node, attribute), text.substr(1));
    if (number == std::trunc(number) && std::fabs(number) < 2147483647.0) parsed = static_cast<long long>(number);
  } else {
    parsed = parse_integer(text);
  }
  if (!parsed || *parsed < -2147483647LL || *parsed > 2147483647LL) {
    fail(node, attribute_text(node, attribute) + " is \"" + value.value() +
                   "\", expected a whole number such as 0 or 12");
  }
  return static_cast<int>(*parsed);
}

int XmlSource::integer_or(const pugi::xml_node& node, const char* attribute, int fallback) const {
  return node.attribute(attribute) ? integer(node, attribute) : fallback;
}

bool XmlSource::boolean_or(const pugi::xml_node& node, const char* attribute,
                           bool fallback) const {
  const pugi::xml_attribute value = node.attribute(attribute);
  if (!value) return fallback;
  std::string text = trimmed(value.value());
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (text == "true" || text == "1") return true;
  if (text == "false" || text == "0") return false;
  fail(node, attribute_text(node, attribute) + " is \"" + value.value() +
                 "\", expected true or false");
}

Point3 XmlSource::point(const pugi::xml_node& node) const {
  return {number(node, "x"), number(node, "y"), number(node, "z")};
}

Point3 XmlSource::child_point(const pugi::xml_node& parent, const char* name) const {
  const pugi::xml_node node = required_child(
      parent, name, std::string("add <") + name + " x=\"...\" y=\"...\" z=\"...\"/>");
  return point(node);
}

}  // namespace damsph::case_impl
