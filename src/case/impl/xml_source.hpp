// A parsed case XML together with its text, so that every element can be
// located by file and line, and the typed attribute readers every part of
// the reader shares (each throws a CaseError naming the element and line).
#pragma once

#include <cstddef>
#include <initializer_list>
#include <string>
#include <vector>

#include <pugixml.hpp>

#include "case/case_spec.hpp"
#include "case/impl/expression.hpp"

namespace damsph::case_impl {

class XmlSource {
 public:
  /// Parses text (UTF-8, with or without a byte-order mark, or UTF-16 LE or
  /// BE, converted to UTF-8 first); malformed XML throws a CaseError at
  /// pugixml's error offset.
  XmlSource(std::string file, const std::string& text);
  XmlSource(const XmlSource&) = delete;
  XmlSource& operator=(const XmlSource&) = delete;

  const std::string& file() const { return file_; }
  pugi::xml_node root() const { return document_.document_element(); }

  SourceLocation where(const pugi::xml_node& node) const;
  int line_of_offset(std::ptrdiff_t offset) const;

  [[noreturn]] void fail(const pugi::xml_node& node, const std::string& what) const;
  void warn(std::vector<CaseWarning>& warnings, const pugi::xml_node& node,
            const std::string& message) const;

  /// The child elements in order, without disabled ones (names starting
  /// with '_', as DualSPHysics skips them).
  static std::vector<pugi::xml_node> elements(const pugi::xml_node& parent);
  /// The first enabled child element with this name, or an empty node.
  static pugi::xml_node child(const pugi::xml_node& parent, const char* name);
  /// As child(), but a missing one is a CaseError at the parent's line.
  pugi::xml_node required_child(const pugi::xml_node& parent, const char* name,
                                const std::string& hint) const;
  /// Warns "element <x> is not supported and was ignored" for each enabled
  /// child whose name is not in known.
  void warn_unknown_children(std::vector<CaseWarning>& warnings, const pugi::xml_node& parent,
                             std::initializer_list<const char*> known) const;
  /// A CaseError for the first enabled child whose name is not in known:
  /// for elements whose unknown parts would change the result (a shape, a motion).
  void reject_unknown_children(const pugi::xml_node& parent,
                               std::initializer_list<const char*> known) const;

  /// The user variables that "#..." attribute values may use (<newvar>):
  /// state of the reading, so changeable through a const XmlSource.
  void set_variable(const std::string& name, double value) const { variables_[name] = value; }
  const Variables& variables() const { return variables_; }
  /// Defines each attribute of <newvar>, <newvarcte> or <setvar> (an
  /// expression, with or without '#'; "comment" attributes are skipped), in order.
  void define_variables(const pugi::xml_node& node) const;

  /// A number attribute: a decimal number, or "#expression" (see expression.hpp);
  /// missing or not a number is a CaseError.
  double number(const pugi::xml_node& node, const char* attribute) const;
  double number_or(const pugi::xml_node& node, const char* attribute, double fallback) const;
  /// A whole-number attribute.
  int integer(const pugi::xml_node& node, const char* attribute) const;
  int integer_or(const pugi::xml_node& node, const char* attribute, int fallback) const;
  /// "true"/"false"/"1"/"0" (any case).
  bool boolean_or(const pugi::xml_node& node, const char* attribute, bool fallback) const;
  /// The attributes x, y, z of an element, all required.
  Point3 point(const pugi::xml_node& node) const;
  /// The attributes x, y, z of the required child element name.
  Point3 child_point(const pugi::xml_node& parent, const char* name) const;

 private:
  /// The value of an expression (text without '#'); what names the attribute for the error.
  double expression(const pugi::xml_node& node, const std::string& what, const std::string& text) const;

  std::string file_;
  std::vector<std::size_t> line_starts_;  // byte offset of the start of each line
  pugi::xml_document document_;
  mutable Variables variables_;
};

}  // namespace damsph::case_impl
