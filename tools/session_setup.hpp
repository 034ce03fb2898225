// Opening a session from the command line: load a BVH (with --input-fps, --units, --start/--end,
// --rig), retarget it, apply --playhead and --window. Shared by meo run, edit and chat.
#pragma once

#include <memory>
#include <optional>

#include "cli_common.hpp"
#include "meo/core/session/session.hpp"

namespace meo::cli {

// The option names the session setup reads (add them to a command's valued options).
const std::vector<std::string>& session_options();

// The infill from --infiller auto|diffusion|spline (default auto: the spline; diffusion loads the
// shipped model, docs/BENCHMARKS.md "In-betweening"), --model-dir and --steps. Prints errors; nullptr on one.
std::shared_ptr<Infiller> make_infiller(const Args& args);

// Prints errors and returns nothing on failure.
std::optional<Session> open_session(const std::string& path, const Args& args);

// Motion `index` as BVH text, on the source rig or canonical.
Expected<std::string> motion_text(const Session& session, int index, bool canonical);

// Motion `index` in the format `path`'s extension names (BVH, glTF, GLB), with a glTF template.
Expected<std::string> motion_bytes(const Session& session, int index, bool canonical, const std::string& path,
                                   const std::string& template_path);

// Writes motion `index` on the source rig (or canonical with --canonical); prints errors.
bool write_motion(const Session& session, int index, const std::string& path, bool canonical);

// The translator a command uses: the offline rule translator, or with --llm an OpenAI-compatible
// endpoint (--llm-url, --llm-model; MEO_LLM_* environment variables otherwise). Prints errors.
const std::vector<std::string>& translator_options();  // valued options it reads
std::unique_ptr<Translator> make_translator(const Args& args);

// After an edit: writes the latest motion to --output (canonical with --canonical), the report to
// --report, prints the summary unless --quiet (with the program and the translator's reading when
// `show_program`). Returns the exit code.
int finish_edit(const Session& session, const EditReport& report, const Args& args, bool show_program);

// A failed edit's message as the user reads it: a question from the model (StatusCode::kQuestion) as
// "the model asks: ... (nothing was changed; ...)", anything else as it is.
std::string edit_failure_text(const Status& status);

// Writes an edit report as JSON; prints errors.
bool write_report(const EditReport& report, const std::string& path);

}  // namespace meo::cli
