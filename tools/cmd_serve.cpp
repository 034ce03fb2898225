// meo serve CLIP [--port N] [--host ADDR] [--context TEXT]: a local web editor (docs/WEB_EDITOR.md).
// The viewer page plus the conversation: instructions, the session's motion stack, each edit's program
// (editable, re-runnable) and report, BVH and GLB downloads. One session behind one mutex, so several tabs
// are safe; motions are addressed by index, never by a path, and downloads are made in memory.
// Connections are guarded against slow and idle clients (serve_connections.hpp), and the session keeps
// to its memory budget, dropping the oldest motions' frames (docs/LIMITS.md, "meo serve").
#include <cstdio>

#ifdef MEO_NO_HTTPLIB
namespace meo::cli {
int cmd_serve(int, char**) {
  std::fprintf(stderr,
               "meo: this meo was built without cpp-httplib, so it cannot serve (install libcpp-httplib-dev, then "
               "reconfigure and rebuild)\n");
  return 1;
}
}  // namespace meo::cli
#else
#include <algorithm>
#include <cctype>
#include <regex>
#include <utility>
#include <vector>
#ifdef __GLIBC__
#include <malloc.h>
#endif

#include "cli_common.hpp"
#include "commands.hpp"
#include "meo/core/program/program_json.hpp"
#include "meo/llm/rule_translator.hpp"
#include "session_setup.hpp"
#include "view/assets.hpp"
#include "view/page.hpp"

// Last: httplib pulls in <resolv.h>, whose `_res` macro breaks Eigen headers included after it.
#include <httplib.h>

#include "serve_connections.hpp"
#include "serve_session_thread.hpp"

namespace meo::cli {

namespace {

using nlohmann::json;

constexpr size_t kMaxRequestBytes = (size_t{1} << 20) + (64u << 10);  // a 1 MiB program plus its JSON
constexpr size_t kMaxInstructionBytes = 4096;
// The motions' JSON sent to the page, cached for the most recently shown ones only: outside the
// session's budget, so bounded on its own (docs/LIMITS.md, "meo serve").
constexpr size_t kCachedMotions = 4;
constexpr size_t kCacheBytes = size_t{64} << 20;

struct Server {
  SessionThread thread;  // runs every request that reads or edits what follows, one at a time
  Session session;
  std::unique_ptr<Translator> translator;
  std::string clip_name;
  // GLB downloads keep this glTF's meshes and skin (--template, or the clip when it is a glTF/GLB,
  // as `meo edit --template` does); "" writes meo's own nodes, skin and animation.
  std::string glb_template;
  // motion_json of recently shown motions, most recent first (kCachedMotions, kCacheBytes).
  std::vector<std::pair<int, std::string> > motion_cache;

  // The JSON of motion `i`, from the cache or made and cached.
  std::string motion_json(int i) {
    for (size_t k = 0; k < motion_cache.size(); ++k) {
      if (motion_cache[k].first == i) {
        std::rotate(motion_cache.begin(), motion_cache.begin() + static_cast<std::ptrdiff_t>(k),
                    motion_cache.begin() + static_cast<std::ptrdiff_t>(k) + 1);
        return motion_cache.front().second;
      }
    }
    const SessionEntry& e = session.entry(i);
    view::ViewMotion v;
    v.name = "motion_" + std::to_string(i);
    v.label = i == 0 ? "the source" : e.instruction;
    v.motion = &e.motion;
    v.source_times = e.source_times;
    v.loaded_from = e.loaded_from;
    if (e.report) v.report_json = report_to_json(*e.report, -1);
    std::string text = view::motion_json(v).dump();
    if (text.size() > kCacheBytes) return text;
    motion_cache.insert(motion_cache.begin(), {i, text});
    size_t bytes = 0, keep = 0;
    while (keep < motion_cache.size() && keep < kCachedMotions &&
           bytes + motion_cache[keep].second.size() <= kCacheBytes) {
      bytes += motion_cache[keep++].second.size();
    }
    motion_cache.resize(keep);
    return text;
  }

  // After an edit: forgets the JSON of motions the budget dropped and gives the memory freed by them
  // and by the edit's scratch back to the system, so the process's size follows what the session
  // keeps (glibc holds on to freed memory otherwise).
  void after_edit() {
    motion_cache.erase(std::remove_if(motion_cache.begin(), motion_cache.end(),
                                      [this](const auto& c) { return session.dropped(c.first); }),
                       motion_cache.end());
#ifdef __GLIBC__
    malloc_trim(0);
#endif
  }

  json entry_json(int i) const {
    const SessionEntry& e = session.entry(i);
    json j = {{"index", i},
              {"name", "motion_" + std::to_string(i)},
              {"loaded_from", e.loaded_from},
              {"instruction", e.instruction},
              {"context", e.context},
              {"reading", e.reading},
              {"program", e.program},
              {"frames", e.motion.frame_count()},
              {"fps", e.motion.fps()},
              {"dropped", e.dropped}};
    j["report"] = e.report ? json::parse(report_to_json(*e.report, -1)) : json(nullptr);
    return j;
  }
  json session_json() const {
    json motions = json::array();
    for (int i = 0; i < session.motion_count(); ++i) motions.push_back(entry_json(i));
    // The budget, and how many motions' frames it dropped (docs/LIMITS.md, "Session memory budget").
    json memory = {{"budget_bytes", session.memory_budget()},
                   {"kept_bytes", session.kept_bytes()},
                   {"dropped", session.dropped_count()}};
    return {{"clip", clip_name}, {"motions", motions}, {"memory", memory}};
  }
};

void send_json(httplib::Response& res, int status, const json& body) {
  res.status = status;
  res.set_content(body.dump(-1, ' ', false, json::error_handler_t::replace), "application/json");
}

void send_error(httplib::Response& res, int status, const std::string& message) {
  send_json(res, status, {{"error", message}});
}

// A .gltf or .glb path (any case): the clip's own file is then the GLB downloads' template.
bool is_gltf_path(const std::string& path) {
  std::string ext = path.substr(path.find_last_of('.') == std::string::npos ? path.size() : path.find_last_of('.'));
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".gltf" || ext == ".glb";
}

// A motion index from the URL (digits only, matched by the route); -1 when it names no motion.
int motion_index(const Server& s, const std::string& digits) {
  long long v = -1;
  if (!parse_int(digits, 0, s.session.motion_count() - 1, &v)) return -1;
  return static_cast<int>(v);
}

// A motion whose frames the budget dropped: sends 410 naming it and returns true.
bool send_if_dropped(const Server& s, int i, httplib::Response& res) {
  if (!s.session.dropped(i)) return false;
  send_error(res, 410,
             "motion_" + std::to_string(i) + "'s frames were dropped to keep the session within its memory budget of " +
                 std::to_string(s.session.entry(i).dropped_budget) +
                 " bytes (its instruction, program and report are kept; docs/LIMITS.md)");
  return true;
}

// The body as a JSON object; sends 400 and returns false otherwise.
bool read_body(const httplib::Request& req, httplib::Response& res, json* out) {
  *out = json::parse(req.body, nullptr, false);
  if (out->is_discarded() || !out->is_object()) {
    send_error(res, 400, "the request body must be a JSON object");
    return false;
  }
  return true;
}

// "from": the motion the edit applies to (absent or null: the translator's choice). Sends 4xx on error.
bool from_field(const Server& s, const json& body, httplib::Response& res, int* from) {
  *from = -1;
  if (!body.contains("from") || body["from"].is_null()) return true;
  if (!body["from"].is_number_integer() || body["from"].get<long long>() < 0 ||
      body["from"].get<long long>() >= s.session.motion_count()) {
    send_error(res, 404, "\"from\" must be a motion index from 0 to " + std::to_string(s.session.motion_count() - 1));
    return false;
  }
  *from = body["from"].get<int>();
  return !send_if_dropped(s, *from, res);
}

bool string_field(const json& body, const std::string& name, size_t max, bool required, httplib::Response& res,
                  std::string* out) {
  if (!body.contains(name) || body[name].is_null()) {
    if (required) send_error(res, 400, "missing \"" + name + "\"");
    return !required;
  }
  if (!body[name].is_string()) {
    send_error(res, 400, "\"" + name + "\" must be a string");
    return false;
  }
  *out = body[name].get<std::string>();
  if (out->size() > max) {
    send_error(res, 413, "\"" + name + "\" is over " + std::to_string(max) + " bytes");
    return false;
  }
  return true;
}

// Motion `req.matches[1]`, or the 404 (no such motion) or 410 (dropped) it gets: -1 then.
int requested_motion(const Server& s, const httplib::Request& req, httplib::Response& res) {
  const int i = motion_index(s, req.matches[1]);
  if (i < 0) {
    send_error(res, 404,
               "no motion " + std::string(req.matches[1]) + ": this session has motions 0 to " +
                   std::to_string(s.session.motion_count() - 1));
    return -1;
  }
  return send_if_dropped(s, i, res) ? -1 : i;
}

// Motion i as a download named motion_i.EXT, made in memory.
void send_download(httplib::Response& res, int i, const std::string& ext, const Expected<std::string>& bytes,
                   const char* type) {
  if (!bytes.ok()) return send_error(res, 500, bytes.status().message());
  res.set_header("Content-Disposition", "attachment; filename=\"motion_" + std::to_string(i) + "." + ext + "\"");
  res.set_content(*bytes, type);
}

// The page and what it reads: the session, each motion's JSON, its BVH and GLB downloads.
void read_routes(httplib::Server& http, Server& s, const std::string& page) {
  http.Get("/", [&page](const httplib::Request&, httplib::Response& res) {
    res.set_content(page, "text/html; charset=utf-8");
  });
  // Browsers ask for it; no icon, and no 404 in their console.
  http.Get("/favicon.ico", [](const httplib::Request&, httplib::Response& res) { res.status = 204; });
  http.Get("/api/session", [&s](const httplib::Request&, httplib::Response& res) {
    s.thread.run([&] { send_json(res, 200, s.session_json()); });
  });
  http.Get(R"(/api/motions/(\d{1,9}))", [&s](const httplib::Request& req, httplib::Response& res) {
    s.thread.run([&] {
      const int i = requested_motion(s, req, res);
      if (i >= 0) res.set_content(s.motion_json(i), "application/json");
    });
  });
  http.Get(R"(/api/motions/(\d{1,9})/bvh)", [&s](const httplib::Request& req, httplib::Response& res) {
    s.thread.run([&] {
      const int i = requested_motion(s, req, res);
      if (i >= 0) send_download(res, i, "bvh", motion_text(s.session, i, false), "application/octet-stream");
    });
  });
  http.Get(R"(/api/motions/(\d{1,9})/glb)", [&s](const httplib::Request& req, httplib::Response& res) {
    s.thread.run([&] {
      const int i = requested_motion(s, req, res);
      if (i < 0) return;
      const std::string name = "motion_" + std::to_string(i) + ".glb";
      send_download(res, i, "glb", motion_bytes(s.session, i, false, name, s.glb_template), "model/gltf-binary");
    });
  });
}

// The requests that edit the session.
void edit_routes(httplib::Server& http, Server& s) {
  http.Post("/api/edit", [&s](const httplib::Request& req, httplib::Response& res) {
    json body;
    if (!read_body(req, res, &body)) return;
    std::string instruction, context;
    if (!string_field(body, "instruction", kMaxInstructionBytes, true, res, &instruction) ||
        !string_field(body, "context", kMaxInstructionBytes, false, res, &context)) {
      return;
    }
    s.thread.run([&] {
      int from = -1;
      if (!from_field(s, body, res, &from)) return;
      // The motion selected in the page, by index: editing an earlier one branches (the result is
      // still the next motion), with no program text rewritten.
      auto r = s.session.edit(instruction, *s.translator, context, from);
      s.after_edit();
      if (!r.ok() && r.status().code() == StatusCode::kQuestion) {
        return send_json(res, 422, {{"error", edit_failure_text(r.status())}, {"question", r.status().message()}});
      }
      if (!r.ok()) return send_error(res, 422, r.status().message());
      send_json(res, 200, s.entry_json(s.session.motion_count() - 1));
    });
  });
  http.Post("/api/run", [&s](const httplib::Request& req, httplib::Response& res) {
    json body;
    if (!read_body(req, res, &body)) return;
    std::string text;
    if (!string_field(body, "program", size_t{1} << 20, true, res, &text)) return;
    auto program = program::parse_any(text);
    if (!program.ok()) return send_error(res, 422, program.status().message());
    s.thread.run([&] {
      int from = -1;
      if (!from_field(s, body, res, &from)) return;
      if (from >= 0) program->load = "motion_" + std::to_string(from);
      program->save = s.session.next_name();  // a re-run is always the next motion
      auto r = s.session.run(*program, "program edited by hand");
      s.after_edit();
      if (!r.ok()) return send_error(res, 422, r.status().message());
      send_json(res, 200, s.entry_json(s.session.motion_count() - 1));
    });
  });
}

// Other web sites the user visits can send requests to this port: a POST must be JSON (a
// cross-site form cannot send that without a CORS preflight, which is never granted), and on a
// loopback address the Host must be that address (no DNS rebinding). `bound_port` is read per request.
void refuse_foreign_requests(httplib::Server& http, bool loopback, const int& bound_port) {
  http.set_pre_routing_handler([loopback, &bound_port](const httplib::Request& req, httplib::Response& res) {
    if (loopback) {
      const std::string h = req.get_header_value("Host");
      const std::string p = ":" + std::to_string(bound_port);
      if (h != "127.0.0.1" + p && h != "localhost" + p && h != "[::1]" + p) {
        send_error(res, 403, "this editor answers only requests for 127.0.0.1" + p + " or localhost" + p);
        return httplib::Server::HandlerResponse::Handled;
      }
    }
    if (req.method == "POST" && req.get_header_value("Content-Type").rfind("application/json", 0) != 0) {
      send_error(res, 415, "POST bodies must be sent as Content-Type: application/json");
      return httplib::Server::HandlerResponse::Handled;
    }
    // A compressed body would be inflated past the size limit (docs/LIMITS.md, "meo serve"); a chunked
    // one is bounded by the connection's request_bytes (serve_connections.hpp).
    const std::string encoding = req.get_header_value("Content-Encoding");
    if (!encoding.empty() && encoding != "identity") {
      send_error(res, 415, "request bodies must not be compressed (Content-Encoding: " + encoding.substr(0, 40) + ")");
      return httplib::Server::HandlerResponse::Handled;
    }
    return httplib::Server::HandlerResponse::Unhandled;
  });
}

// The GLB downloads' template (Server::glb_template): --template, checked against the clip now rather
// than at the first download, or the clip itself when it is a glTF. False after printing why.
bool glb_template_option(const Args& args, const std::string& clip, const Session& session, std::string* out) {
  *out = args.has("template") ? args.get("template") : is_gltf_path(clip) ? clip : "";
  if (!args.has("template")) return true;
  auto probe = motion_bytes(session, 0, false, "motion_0.glb", *out);
  if (!probe.ok()) std::fprintf(stderr, "meo: --template: %s\n", probe.status().message().c_str());
  return probe.ok();
}

}  // namespace

int cmd_serve(int argc, char** argv) {
  Args args;
  std::vector<std::string> valued = session_options();
  valued.insert(valued.end(), {"port", "host", "context"});
  valued.insert(valued.end(), translator_options().begin(), translator_options().end());
  if (!parse_args(argc, argv, {"llm"}, valued, &args)) return 2;
  if (args.positional.size() != 1) {
    return usage_error("serve");
  }
  if (!view::kHaveThree) {
    std::fprintf(stderr,
                 "meo: meo serve needs three.js, which was not bundled: node_modules/three was not found when "
                 "meo was configured (run `npm ci` in the source tree, then reconfigure and rebuild)\n");
    return 1;
  }
  int port = 8765;
  if (!int_option(args, "port", 0, 65535, &port)) return 2;
  const std::string host = args.get("host", "127.0.0.1");
  auto session = open_session(args.positional[0], args);
  if (!session) return 1;
  auto translator = make_translator(args);
  if (!translator) return 2;
  // The learned infill (--infiller diffusion) loads its model on first use (seconds): load it now, on
  // a copy of the session and with the offline rules (never the LLM), so the first edit from the page
  // is as fast as the others. The spline (the default) has nothing to load. A failure changes nothing.
  // The notes reader's language libraries (hunspell, Snowball, WordNet; docs/NATURAL_LANGUAGE.md,
  // "The language libraries") are opened by the first note that needs them: open them now, for the
  // same reason. What they hold is the process's, not the session's (outside its memory budget).
  (void)llm::probe_language_libraries();
  if (args.get("infiller") == "diffusion") {
    Session warm = *session;
    std::fprintf(stderr, "meo serve: loading the diffusion model...\n");
    llm::RuleTranslator rules;
    (void)warm.edit("kick higher", rules, "");
  }
  Server s{{}, std::move(*session), std::move(translator), {}, {}, {}};
  const std::string& path = args.positional[0];
  s.clip_name = path.substr(path.find_last_of('/') == std::string::npos ? 0 : path.find_last_of('/') + 1);
  if (!glb_template_option(args, path, s.session, &s.glb_template)) return 2;
  json data = {{"format", "meo-view"},
               {"version", 1},
               {"skeleton", view::skeleton_json()},
               {"title", s.clip_name},
               {"motions", json::array()},
               {"context", args.get("context")}};
  auto page = view::make_page(s.clip_name + " - meo serve", "serve", data);
  if (!page.ok()) {
    std::fprintf(stderr, "meo: %s\n", page.status().message().c_str());
    return 1;
  }
  GuardedServer http{ConnectionLimits{}};
  http.set_payload_max_length(kMaxRequestBytes);
  http.set_error_handler([](const httplib::Request&, httplib::Response& res) {
    if (res.body.empty()) {
      res.set_content(json{{"error", "HTTP " + std::to_string(res.status)}}.dump(), "application/json");
    }
  });
  read_routes(http, s, *page);
  edit_routes(http, s);
  const bool loopback = host == "127.0.0.1" || host == "localhost" || host == "::1";
  int bound_port = 0;
  refuse_foreign_requests(http, loopback, bound_port);
  if (!loopback) {
    std::fprintf(stderr,
                 "meo: warning: serving on %s: anyone who can reach this address can edit this session and "
                 "download its motions; meo serve has no login\n",
                 host.c_str());
  }
  const int bound = port == 0 ? http.bind_to_any_port(host) : (http.bind_to_port(host, port) ? port : -1);
  bound_port = bound;
  if (bound < 0) {
    std::fprintf(stderr, "meo: cannot listen on %s port %d (in use, or not an address of this host)\n", host.c_str(),
                 port);
    return 1;
  }
  std::printf("meo serve: %s at http://%s:%d/ (Ctrl-C to stop)\n", s.clip_name.c_str(), host.c_str(), bound);
  std::fflush(stdout);
  return http.listen_after_bind() ? 0 : 1;
}

}  // namespace meo::cli
#endif  // MEO_NO_HTTPLIB
