// The BVH writer's own layout check (include/meo/core/bvh/bvh_layout.hpp).
#include "meo/core/bvh/bvh_layout.hpp"

#include <algorithm>
#include <unordered_set>
#include <vector>

namespace meo {
namespace {

bool unwritable(char c) {
  const auto u = static_cast<unsigned char>(c);
  return u < 0x20 || u == 0x7f || c == '{' || c == '}';
}

bool blank(char c) { return c == ' ' || c == '\t'; }

std::string shown(std::string_view name) {
  std::string s(name.substr(0, 60));
  for (char& c : s)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
  return s;
}

}  // namespace

const char* bvh_name_problem(std::string_view name) {
  if (name.empty()) return "is empty; every joint needs a name";
  if (std::any_of(name.begin(), name.end(), unwritable)) {
    return "contains a control character or a brace, which BVH cannot hold";
  }
  if (blank(name.front()) || blank(name.back())) return "starts or ends with a blank, which BVH readers trim";
  return nullptr;
}

std::string bvh_safe_name(std::string_view name) {
  std::string s(name);
  for (char& c : s)
    if (unwritable(c)) c = '_';
  const size_t first = s.find_first_not_of(" \t");
  if (first == std::string::npos) return "joint";
  const size_t last = s.find_last_not_of(" \t");
  return s.substr(first, last - first + 1);
}

Status check_bvh_layout(const Skeleton& sk, const std::string& what) {
  const int n = sk.joint_count();
  if (n == 0) return InvalidArgument(what + ": the skeleton has no joints, and a BVH needs a ROOT");
  const auto bad = [&](int j, const std::string& problem) {
    return InvalidArgument(what + ": joint " + std::to_string(j) + " ('" + shown(sk.joint(j).name) + "') " + problem +
                           "; nothing was written");
  };
  std::vector<char> has_children(static_cast<size_t>(n), 0);
  for (int j = 0; j < n; ++j) {
    const Joint& joint = sk.joint(j);
    if (j == 0 && joint.parent != -1) return bad(j, "is the root but has a parent");
    if (j == 0 && joint.end_site) return bad(j, "is the root but is marked as an End Site");
    if (j > 0 && (joint.parent < 0 || joint.parent >= j)) return bad(j, "has no earlier parent");
    if (j > 0) has_children[static_cast<size_t>(joint.parent)] = 1;
    if (joint.end_site && !joint.channels.empty()) {
      return bad(j, "is an End Site with " + std::to_string(joint.channels.size()) +
                        " channels (an End Site holds a position only)");
    }
    if (joint.channels.size() > 6) {
      return bad(j, "has " + std::to_string(joint.channels.size()) + " channels (at most 6)");
    }
    for (size_t a = 0; a < joint.channels.size(); ++a) {
      for (size_t b = a + 1; b < joint.channels.size(); ++b) {
        if (joint.channels[a] == joint.channels[b]) return bad(j, "lists a channel twice");
      }
    }
    if (!joint.end_site) {
      if (const char* p = bvh_name_problem(joint.name)) return bad(j, std::string("has a name that ") + p);
    }
  }
  for (int j = 0; j < n; ++j) {
    if (sk.joint(j).end_site && has_children[static_cast<size_t>(j)]) return bad(j, "is an End Site with children");
  }
  // Names as the reader makes them, in the order it meets them (depth-first, children in index order):
  // a JOINT whose name is already taken, by a joint or a named End Site, is refused there.
  std::vector<std::vector<int>> children(static_cast<size_t>(n));
  for (int j = 1; j < n; ++j) children[static_cast<size_t>(sk.parent(j))].push_back(j);
  std::vector<int> end_sites(static_cast<size_t>(n), 0);
  std::unordered_set<std::string> names;
  std::vector<int> todo = {0};
  while (!todo.empty()) {
    const int j = todo.back();
    todo.pop_back();
    const Joint& joint = sk.joint(j);
    if (joint.end_site) {
      const std::string& parent = sk.joint(joint.parent).name;
      const int k = end_sites[static_cast<size_t>(joint.parent)]++;
      names.insert(parent + (k == 0 ? "_End" : "_End" + std::to_string(k + 1)));
    } else if (!names.insert(joint.name).second) {
      return bad(j, "has a name another joint (or an End Site's \"<parent>_End\") already has");
    }
    const auto& kids = children[static_cast<size_t>(j)];
    for (auto it = kids.rbegin(); it != kids.rend(); ++it) todo.push_back(*it);
  }
  return Status::Ok();
}

}  // namespace meo
