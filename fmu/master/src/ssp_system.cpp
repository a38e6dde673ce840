#include "ssp_system.hpp"

#include "single_fmu_system.hpp"
#include "zip_archive.hpp"

#include <pugixml.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace aerowrench::cosim {
namespace {

// pugixml is not namespace-aware: match elements by local name (prefix stripped).
const char* local_name(const pugi::xml_node& node) {
  const char* name = node.name();
  const char* colon = std::strrchr(name, ':');
  return colon ? colon + 1 : name;
}

pugi::xml_node child(const pugi::xml_node& parent, const char* name) {
  for (const pugi::xml_node c : parent.children()) {
    if (c.type() == pugi::node_element && std::strcmp(local_name(c), name) == 0) return c;
  }
  return {};
}

std::vector<pugi::xml_node> children(const pugi::xml_node& parent, const char* name) {
  std::vector<pugi::xml_node> out;
  for (const pugi::xml_node c : parent.children()) {
    if (c.type() == pugi::node_element && std::strcmp(local_name(c), name) == 0) out.push_back(c);
  }
  return out;
}

// A text file of the system (.ssd, .ssv): a regular file of at most kMaxTextBytes.
std::string read_text(const std::filesystem::path& file) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(file, error)) {
    throw std::runtime_error(file.string() + " is not a regular file");
  }
  const std::uintmax_t size = std::filesystem::file_size(file, error);
  if (error) throw std::runtime_error("cannot read the size of " + file.string());
  if (size > kMaxTextBytes) {
    throw std::runtime_error(file.string() + " has " + std::to_string(size) + " bytes, more than " +
                             std::to_string(kMaxTextBytes) + " (64 MiB)");
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + file.string());
  std::string text(static_cast<size_t>(size), '\0');
  in.read(text.data(), static_cast<std::streamsize>(size));
  if (in.gcount() != static_cast<std::streamsize>(size)) {
    throw std::runtime_error("cannot read " + file.string());
  }
  return text;
}

double parse_double(const std::string& text, const std::string& what) {
  double value = 0.0;
  try {
    size_t used = 0;
    value = std::stod(text, &used);
    if (used != text.size()) throw std::invalid_argument(text);
  } catch (const std::exception&) {
    throw std::runtime_error(what + ": '" + text + "' is not a number");
  }
  if (!std::isfinite(value)) throw std::runtime_error(what + ": '" + text + "' is not finite");
  return value;
}

// The aerowrench annotation element <aw:NAME .../> under an element's ssc:Annotations.
pugi::xml_node aerowrench_annotation(const pugi::xml_node& element, const char* name) {
  for (const pugi::xml_node annotation : children(child(element, "Annotations"), "Annotation")) {
    if (std::strcmp(annotation.attribute("type").as_string(), kAnnotationType) == 0) {
      if (const pugi::xml_node node = child(annotation, name)) return node;
    }
  }
  return {};
}

struct NamedValue {
  std::string name, type, value;
};

std::vector<NamedValue> parameter_set_values(const pugi::xml_node& set, const std::string& prefix,
                                             const std::string& origin) {
  std::vector<NamedValue> out;
  for (const pugi::xml_node p : children(child(set, "Parameters"), "Parameter")) {
    const std::string name = p.attribute("name").as_string();
    if (name.empty()) throw std::runtime_error(origin + ": an ssv:Parameter has no name");
    bool found = false;
    for (const char* type : {"Real", "Integer", "Boolean", "String", "Enumeration"}) {
      if (const pugi::xml_node v = child(p, type)) {
        const pugi::xml_attribute value = v.attribute("value");
        if (!value) throw std::runtime_error(origin + ": parameter '" + name + "' has no value");
        out.push_back({prefix + name, type, value.as_string()});
        found = true;
        break;
      }
    }
    if (!found) {
      throw std::runtime_error(origin + ": parameter '" + name +
                               "' has no Real/Integer/Boolean/String/Enumeration value");
    }
  }
  return out;
}

std::vector<NamedValue> binding_values(const pugi::xml_node& element,
                                       const std::filesystem::path& ssd_folder,
                                       const std::string& origin) {
  std::vector<NamedValue> out;
  for (const pugi::xml_node b : children(child(element, "ParameterBindings"), "ParameterBinding")) {
    const std::string type = b.attribute("type").as_string("application/x-ssp-parameter-set");
    if (type != "application/x-ssp-parameter-set") {
      throw std::runtime_error(origin + ": parameter binding type '" + type + "' not supported");
    }
    if (child(b, "ParameterMapping")) {
      throw std::runtime_error(origin + ": ssd:ParameterMapping is not supported");
    }
    const std::string prefix = b.attribute("prefix").as_string();
    const std::string source = b.attribute("source").as_string();
    std::vector<NamedValue> values;
    if (!source.empty()) {
      if (std::string(b.attribute("sourceBase").as_string("SSD")) != "SSD") {
        throw std::runtime_error(origin +
                                 ": ParameterBinding sourceBase='component' not supported");
      }
      const std::filesystem::path ssv = ssd_folder / source;
      pugi::xml_document doc;
      const std::string text = read_text(ssv);
      if (!doc.load_string(text.c_str())) throw std::runtime_error(ssv.string() + ": XML error");
      values = parameter_set_values(doc.document_element(), prefix, ssv.string());
    } else if (const pugi::xml_node inline_values = child(b, "ParameterValues")) {
      values = parameter_set_values(child(inline_values, "ParameterSet"), prefix, origin);
    }
    out.insert(out.end(), values.begin(), values.end());
  }
  return out;
}

std::filesystem::path resolve_source(const std::string& source,
                                     const std::filesystem::path& folder) {
  std::string path = source;
  if (path.rfind("file://", 0) == 0)
    path = path.substr(7);
  else if (path.rfind("file:", 0) == 0)
    path = path.substr(5);
  const std::filesystem::path p(path);
  return p.is_absolute() ? p : folder / p;
}

}  // namespace

SspSystem parse_ssd(const std::string& xml_text, const std::filesystem::path& ssd_folder,
                    const std::string& origin) {
  pugi::xml_document doc;
  const pugi::xml_parse_result parsed = doc.load_string(xml_text.c_str());
  if (!parsed) throw std::runtime_error(origin + ": XML error: " + parsed.description());
  const pugi::xml_node root = doc.document_element();
  if (std::strcmp(local_name(root), "SystemStructureDescription") != 0) {
    throw std::runtime_error(origin + ": the root element is not ssd:SystemStructureDescription");
  }
  const pugi::xml_node system = child(root, "System");
  if (!system) throw std::runtime_error(origin + ": no ssd:System element");

  SspSystem out;
  out.name = system.attribute("name").as_string();
  const pugi::xml_node elements = child(system, "Elements");
  if (!children(elements, "System").empty()) {
    throw std::runtime_error(origin + ": nested ssd:System elements are not supported");
  }
  std::vector<NamedValue> component_level;
  for (const pugi::xml_node c : children(elements, "Component")) {
    SspComponent component;
    component.name = c.attribute("name").as_string();
    if (component.name.empty()) throw std::runtime_error(origin + ": a component has no name");
    for (const auto& other : out.components) {
      if (other.name == component.name) {
        throw std::runtime_error(origin + ": two components are named '" + component.name + "'");
      }
    }
    const std::string type = c.attribute("type").as_string("application/x-fmu-sharedlibrary");
    if (type != "application/x-fmu-sharedlibrary") {
      throw std::runtime_error(origin + ": component '" + component.name + "' has type '" + type +
                               "'; only FMUs are supported");
    }
    const std::string source = c.attribute("source").as_string();
    if (source.empty()) {
      throw std::runtime_error(origin + ": component '" + component.name + "' has no source");
    }
    component.source = resolve_source(source, ssd_folder);
    for (const pugi::xml_node k : children(child(c, "Connectors"), "Connector")) {
      component.connectors.push_back(
          {k.attribute("name").as_string(), k.attribute("kind").as_string()});
    }
    for (auto& v : binding_values(c, ssd_folder, origin + ": component '" + component.name + "'")) {
      v.name = component.name + "." + v.name;
      component_level.push_back(std::move(v));
    }
    out.components.push_back(std::move(component));
  }
  if (out.components.empty()) throw std::runtime_error(origin + ": the system has no components");

  for (const pugi::xml_node k : children(child(system, "Connections"), "Connection")) {
    SspConnection connection;
    connection.start_element = k.attribute("startElement").as_string();
    connection.start_connector = k.attribute("startConnector").as_string();
    connection.end_element = k.attribute("endElement").as_string();
    connection.end_connector = k.attribute("endConnector").as_string();
    const std::string label = connection.start_element + "." + connection.start_connector + " -> " +
                              connection.end_element + "." + connection.end_connector;
    if (connection.start_element.empty() || connection.end_element.empty()) {
      throw std::runtime_error(origin + ": connection " + label +
                               " uses a system connector; only component-to-component "
                               "connections are supported");
    }
    if (child(k, "LinearTransformation") || child(k, "BooleanMappingTransformation") ||
        child(k, "IntegerMappingTransformation") || child(k, "EnumerationMappingTransformation")) {
      throw std::runtime_error(origin + ": connection " + label +
                               ": transformations are not supported");
    }
    if (const pugi::xml_node a = aerowrench_annotation(k, "Connection")) {
      if (const pugi::xml_attribute delay = a.attribute("delay")) {
        connection.delay_s =
            parse_double(delay.as_string(), origin + ": connection " + label + " delay");
      }
    }
    out.connections.push_back(std::move(connection));
  }

  std::vector<NamedValue> all = std::move(component_level);
  for (auto& v : binding_values(system, ssd_folder, origin + ": system"))
    all.push_back(std::move(v));
  for (const auto& v : all) {
    const SspComponent* owner = nullptr;
    for (const auto& c : out.components) {
      if (v.name.size() > c.name.size() + 1 && v.name.compare(0, c.name.size(), c.name) == 0 &&
          v.name[c.name.size()] == '.' && (!owner || c.name.size() > owner->name.size())) {
        owner = &c;
      }
    }
    if (!owner) {
      out.warnings.push_back("parameter '" + v.name + "' matches no component; ignored");
      continue;
    }
    out.parameters.push_back({owner->name, v.name.substr(owner->name.size() + 1), v.type, v.value});
  }

  if (const pugi::xml_node experiment = child(root, "DefaultExperiment")) {
    if (const auto a = experiment.attribute("startTime")) {
      out.start_time = parse_double(a.as_string(), origin + ": DefaultExperiment startTime");
    }
    if (const auto a = experiment.attribute("stopTime")) {
      out.stop_time = parse_double(a.as_string(), origin + ": DefaultExperiment stopTime");
    }
    if (const pugi::xml_node master = aerowrench_annotation(experiment, "Master")) {
      if (const auto a = master.attribute("stepSize")) {
        out.step_size = parse_double(a.as_string(), origin + ": Master stepSize");
      }
      if (const auto a = master.attribute("algorithm")) out.algorithm = a.as_string();
    }
  }
  return out;
}

LoadedSystem load_system(const std::filesystem::path& file) {
  if (!std::filesystem::is_regular_file(file)) {
    throw std::runtime_error("system file " + file.string() + " does not exist");
  }
  LoadedSystem loaded;
  if (is_fmu_file(file)) {
    loaded.system = single_fmu_system(file);
    return loaded;
  }
  std::filesystem::path ssd = file;
  if (is_zip_file(file)) {
    loaded.unzipped = std::make_unique<TempDir>("aerowrench-ssp-");
    extract_zip(file, loaded.unzipped->path());
    ssd = loaded.unzipped->path() / "SystemStructure.ssd";
    if (!std::filesystem::is_regular_file(ssd)) {
      throw std::runtime_error(file.string() + " has no SystemStructure.ssd at its root");
    }
  }
  const std::filesystem::path folder = std::filesystem::absolute(ssd).parent_path();
  loaded.system = parse_ssd(read_text(ssd), folder, file.string());
  return loaded;
}

}  // namespace aerowrench::cosim
