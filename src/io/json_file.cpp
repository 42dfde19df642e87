#include "json_file.hpp"

#include <fstream>
#include <iterator>
#include <set>
#include <vector>

namespace washout::io {

nlohmann::json read_json_file(const std::string& path) {
  auto fail = [&path](const std::string& why) { return JsonFileError(path + ": " + why); };
  std::ifstream in(path, std::ios::binary);
  if (!in) throw fail("cannot open file");
  std::string text;
  text.resize(kMaxJsonBytes + 1);
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > kMaxJsonBytes)
    throw fail("larger than " + std::to_string(kMaxJsonBytes) + " bytes");
  // The parser's callback sees each value's depth and each object's keys as they come:
  // refused before anything deep is built (nlohmann's own recursion is in dump and
  // the destructor, not in its parser).
  std::vector<std::set<std::string>> keys;
  using Event = nlohmann::json::parse_event_t;
  const nlohmann::json::parser_callback_t check = [&](int depth, Event event,
                                                      nlohmann::json& parsed) {
    if (depth > kMaxJsonDepth)
      throw fail("nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    if (event == Event::object_start) keys.emplace_back();
    if (event == Event::object_end && !keys.empty()) keys.pop_back();
    if (event == Event::key && !keys.empty() &&
        !keys.back().insert(parsed.get<std::string>()).second)
      throw fail("key \"" + parsed.get<std::string>() + "\" appears twice in one object");
    return true;
  };
  try {
    return nlohmann::json::parse(text, check);
  } catch (const nlohmann::json::exception& e) {
    throw fail(std::string("not JSON: ") + e.what());
  }
}

}  // namespace washout::io
