// An XML model file (MJCF or URDF) parsed with tinyxml2 for vmsim's own checks and rewrites
// before MuJoCo sees it, and written back with every element on its original line, so that
// the line numbers in MuJoCo's messages stay those of the user's file.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <tinyxml2.h>

namespace vmsim {

struct XmlFile {
  std::string path;  // as given (for messages)
  std::string text;  // the file's bytes
  std::unique_ptr<tinyxml2::XMLDocument> doc;
  bool changed = false;  // set by a rewrite: write it back with writeXml()
};

// Reads and parses `path`. Throws ConfigError "<path>:<line>: not well-formed XML: ..." (also
// for an empty file or one without a root element).
XmlFile readXmlFile(const std::string& path);

// Parses XML text held in memory; `path` names it in messages.
XmlFile parseXmlText(const std::string& text, const std::string& path);

// The document as XML text, each element's start tag on the line it had when parsed
// (elements added by a rewrite follow on the current line). Comments are dropped.
std::string writeXml(const tinyxml2::XMLDocument& doc);

// "<path>:<line>: <element>" for messages about one element.
std::string describeElement(const std::string& path, const tinyxml2::XMLElement& e);

// "<path>:<line>: <element name='NAME'>" (the name clipped; "<element>" when it has none).
std::string describeNamedElement(const std::string& path, const tinyxml2::XMLElement& e);

// "<path>:<line>: <element name='NAME'>: attribute 'ATTR' = 'VALUE'" (the name when the
// element has one, the value clipped), for messages about one attribute.
std::string describeAttribute(const std::string& path, const tinyxml2::XMLElement& e, const char* attribute);

// The numbers of an attribute's text: every whitespace-separated token a whole decimal
// number as strtod reads it (nan and inf included: the caller decides). False when a token
// is not a number or there is none.
bool readNumbers(const char* text, std::vector<double>* out);

}  // namespace vmsim
