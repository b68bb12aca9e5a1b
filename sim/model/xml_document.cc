#include "sim/model/xml_document.h"

#include <cstdlib>

#include "core/config/config_schema.h"
#include "core/io/text_file.h"

namespace vmsim {
namespace {

void escape(const char* s, bool attribute, std::string* out) {
  for (; *s; ++s) {
    switch (*s) {
      case '&': *out += "&amp;"; break;
      case '<': *out += "&lt;"; break;
      case '>': *out += "&gt;"; break;
      case '"':
        if (attribute) {
          *out += "&quot;";
          break;
        }
        [[fallthrough]];
      default: *out += *s;
    }
  }
}

class LineKeepingWriter {
 public:
  std::string text;

  void node(const tinyxml2::XMLNode& n) {
    if (const tinyxml2::XMLElement* e = n.ToElement()) {
      element(*e);
    } else if (const tinyxml2::XMLText* t = n.ToText()) {
      escape(t->Value(), false, &text);
      line_ += countNewlines(t->Value());
    }
    // Declarations, comments and unknown nodes carry nothing MuJoCo reads.
  }

 private:
  int line_ = 1;

  static int countNewlines(const char* s) {
    int k = 0;
    for (; *s; ++s) k += *s == '\n';
    return k;
  }

  void element(const tinyxml2::XMLElement& e) {
    while (line_ < e.GetLineNum()) {
      text += '\n';
      ++line_;
    }
    text += '<';
    text += e.Name();
    for (const tinyxml2::XMLAttribute* a = e.FirstAttribute(); a; a = a->Next()) {
      text += ' ';
      text += a->Name();
      text += "=\"";
      escape(a->Value(), true, &text);
      text += '"';
    }
    if (e.NoChildren()) {
      text += "/>";
      return;
    }
    text += '>';
    for (const tinyxml2::XMLNode* c = e.FirstChild(); c; c = c->NextSibling()) node(*c);
    text += "</";
    text += e.Name();
    text += '>';
  }
};

}  // namespace

XmlFile parseXmlText(const std::string& text, const std::string& path) {
  XmlFile f;
  f.path = path;
  f.text = text;
  f.doc = std::make_unique<tinyxml2::XMLDocument>(true, tinyxml2::PRESERVE_WHITESPACE);
  if (f.doc->Parse(f.text.data(), f.text.size()) != tinyxml2::XML_SUCCESS) {
    const int line = f.doc->ErrorLineNum();
    throw ConfigError(path + (line > 0 ? ":" + std::to_string(line) : "") + ": not well-formed XML (" +
                      f.doc->ErrorName() + "); an MJCF model has a <mujoco> root element, a URDF one <robot>");
  }
  if (!f.doc->RootElement()) {
    throw ConfigError(path +
                      ": no XML element in the file; an MJCF model has a <mujoco> root element, a URDF one <robot>");
  }
  return f;
}

XmlFile readXmlFile(const std::string& path) { return parseXmlText(readInputFile(path, "model file"), path); }

std::string writeXml(const tinyxml2::XMLDocument& doc) {
  LineKeepingWriter w;
  for (const tinyxml2::XMLNode* c = doc.FirstChild(); c; c = c->NextSibling()) w.node(*c);
  w.text += '\n';
  return w.text;
}

std::string describeElement(const std::string& path, const tinyxml2::XMLElement& e) {
  return path + ":" + std::to_string(e.GetLineNum()) + ": <" + e.Name() + ">";
}

std::string describeNamedElement(const std::string& path, const tinyxml2::XMLElement& e) {
  const char* name = e.Attribute("name");
  return path + ":" + std::to_string(e.GetLineNum()) + ": <" + e.Name() +
         (name ? " name='" + clipForMessage(name) + "'" : std::string()) + ">";
}

std::string describeAttribute(const std::string& path, const tinyxml2::XMLElement& e, const char* attribute) {
  const char* value = e.Attribute(attribute);
  return describeNamedElement(path, e) + ": attribute '" + attribute + "'" +
         (value ? " = '" + clipForMessage(value) + "'" : std::string(" (not given)"));
}

bool readNumbers(const char* text, std::vector<double>* out) {
  out->clear();
  if (!text) return false;
  const char* p = text;
  for (;;) {
    while (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r') ++p;
    if (!*p) break;
    char* end = nullptr;
    const double v = std::strtod(p, &end);
    const bool separated = *end == '\0' || *end == ' ' || *end == '\t' || *end == '\n' || *end == '\r';
    if (end == p || !separated) return false;
    out->push_back(v);
    p = end;
  }
  return !out->empty();
}

}  // namespace vmsim
