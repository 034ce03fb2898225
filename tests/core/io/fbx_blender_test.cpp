// FBX files written by Blender, read back by meo (docs/FORMATS.md, "FBX"). For the first clip
// of every rig in the mocap manifest: meo reads the BVH and writes its skeleton and world poses as
// JSON; Blender (tests/blender/fbx_export.py) builds an armature and action from them, exports an
// FBX and writes the bone world positions it evaluates per frame; meo reads the FBX and its joint
// positions must match Blender's within 1 mm, with the body height of the BVH. Variants cover
// Blender's scale options, a centimetre scene, a Z-up export, leaf bones and Mixamo names. Then
// bad files: an FBX without animation and a truncated FBX are clear errors naming the file.
// Then the path from meo's glTF: meo writes the clip as .glb, Blender imports it with its glTF
// importer and exports FBX (tests/blender/gltf_to_fbx.py, next to SCRIPT), and meo's reading of
// that FBX must match meo's own FK of the BVH, joint by joint (by name) on every frame, within 1 mm.
// Usage: fbx_blender_test SCRIPT WORK_DIR. Exit 77 (skip) only when blender is not installed.
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "manifest.hpp"
#include "meo/core/bvh/bvh_reader.hpp"
#include "meo/core/fk.hpp"
#include "meo/core/io/fbx_reader.hpp"
#include "meo/core/io/motion_file.hpp"
#include "meo/core/resample.hpp"
#include "meo/core/rig/retarget.hpp"
#include "meo/core/rig/rig_map.hpp"

using nlohmann::json;

namespace {

std::string find_blender() {
  if (const char* b = std::getenv("MEO_BLENDER"); b && *b) return b;
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  std::string d;
  while (std::getline(dirs, d, ':')) {
    const std::string p = (d.empty() ? "." : d) + "/blender";
    if (::access(p.c_str(), X_OK) == 0) return p;
  }
  return "";
}

struct Case {
  std::string rig;
  std::string options;  // fbx_export.py options
  std::string label;
  double factor = 1.0;  // the size the file gives the character, against Blender's scene
  bool mixamo = false;  // rename the rig's mapped joints to Mixamo's names ("mixamorig:Hips", ...)
};

int failures = 0;
void fail(const std::string& m) {
  std::cerr << "FAIL: " << m << "\n";
  ++failures;
}

json motion_json(const meo::Motion& m) {
  json j;
  j["fps"] = m.fps();
  const auto& sk = m.skeleton();
  for (int i = 0; i < sk.joint_count(); ++i) {
    j["names"].push_back(sk.joint(i).name);
    j["parents"].push_back(sk.parent(i));
  }
  const auto rest = meo::rest_pose(sk);
  for (const auto& p : rest.positions) j["rest"].push_back({p.x(), p.y(), p.z()});
  meo::WorldPose pose;
  for (int f = 0; f < m.frame_count(); ++f) {
    meo::compute_world_pose(m, f, &pose);
    json fr;
    for (const auto& p : pose.positions) fr["positions"].push_back({p.x(), p.y(), p.z()});
    for (const auto& q : pose.rotations) fr["rotations"].push_back({q.x(), q.y(), q.z(), q.w()});
    j["frames"].push_back(fr);
  }
  return j;
}

double body_height(const meo::Motion& m, std::string* rig) {
  auto r = meo::retarget_to_canonical(m);
  if (!r.ok()) {
    fail(m.source_name() + ": retarget: " + r.status().message());
    return 0;
  }
  *rig = r->binding.map.name;
  return r->binding.body_height;
}

// `m` on the skeleton `sk` (same topology and channels), lengths divided by `factor`.
meo::Motion with_skeleton(const meo::Motion& m, meo::Skeleton sk, double factor) {
  for (int j = 0; j < sk.joint_count(); ++j) sk.joint(j).offset /= factor;
  meo::Motion out(sk, m.fps(), m.frame_count());
  for (int f = 0; f < m.frame_count(); ++f) {
    for (int j = 0; j < sk.joint_count(); ++j) out.rotation(f, j) = m.rotation(f, j);
    for (int j : sk.translating_joints()) out.set_translation(f, j, m.translation(f, j) / factor);
  }
  out.set_source_name(m.source_name());
  return out;
}

// The clip with the joints its rig map resolves renamed to the built-in mixamo map's names.
meo::Motion mixamo_named(const meo::Motion& m) {
  auto resolved = meo::detect_rig(m.skeleton());
  auto mixamo = meo::builtin_rig_map("mixamo");
  meo::Skeleton sk = m.skeleton();
  if (!resolved.ok() || !mixamo.ok()) {
    fail("mixamo renaming: " + (resolved.ok() ? mixamo.status().message() : resolved.status().message()));
    return m;
  }
  for (size_t c = 0; c < resolved->source_joint.size(); ++c) {
    const int j = resolved->source_joint[c];
    if (j >= 0 && !mixamo->candidates[c].empty()) sk.joint(j).name = "mixamorig:" + mixamo->candidates[c][0];
  }
  return with_skeleton(m, sk, 1.0);
}

int run(const std::string& cmd) {
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: fbx_blender_test SCRIPT WORK_DIR\n";
    return 2;
  }
  const std::string script = argv[1], work = argv[2];
  const std::string blender = find_blender();
  if (blender.empty()) {
    std::cout << "SKIP: blender is not installed (not on PATH, MEO_BLENDER unset)\n";
    return 77;
  }
  ::mkdir(work.c_str(), 0755);

  // The first clip of each rig in the manifest.
  std::map<std::string, std::string> clip_of;
  for (const auto& row : meo::test::read_manifest()) clip_of.emplace(row.rig, row.path);
  const std::vector<Case> cases = {
      {"bandai", "", "default export"},
      {"cc", "", "default export"},
      {"cmu31", "", "default export"},
      {"daz", "", "default export"},
      {"cc", "--scale-options FBX_SCALE_ALL", "Apply Scalings: All"},
      {"daz", "--scene-unit 0.01 --scale-options FBX_SCALE_UNITS", "centimetre scene, Apply Scalings: FBX Units"},
      {"daz", "--global-scale 0.01", "global scale 0.01 (a character 1/100 the size)", 0.01},
      {"cmu31", "--up Z --forward Y --leaf-bones --prefix mixamorig:", "Z up, leaf bones, a mixamorig: prefix"},
      {"cc", "", "Mixamo's joint names (mixamorig:Hips, ...)", 1.0, true},
  };
  constexpr int kFrames = 40;
  std::string first_fbx;
  for (size_t c = 0; c < cases.size(); ++c) {
    const Case& k = cases[c];
    if (!clip_of.count(k.rig)) {
      fail("no clip of rig " + k.rig + " in the manifest");
      continue;
    }
    auto bvh = meo::read_bvh_file(clip_of[k.rig]);
    if (!bvh.ok()) {
      fail(bvh.status().message());
      continue;
    }
    auto clipped = meo::clip(*bvh, 0, std::min(kFrames, bvh->frame_count()));
    if (!clipped.ok()) {
      fail(clipped.status().message());
      continue;
    }
    const meo::Motion src = k.mixamo ? mixamo_named(*clipped) : *clipped;
    const std::string stem = work + "/case" + std::to_string(c) + "_" + k.rig;
    {
      std::ofstream out(stem + ".motion.json");
      out << motion_json(src).dump();
    }
    const std::string cmd = "'" + blender + "' -b --factory-startup --python '" + script + "' -- '" + stem +
                            ".motion.json' '" + stem + ".fbx' '" + stem + ".blender.json' " + k.options + " > '" +
                            stem + ".blender.log' 2>&1";
    if (run(cmd) != 0) {
      fail(k.rig + " (" + k.label + "): blender failed; see " + stem + ".blender.log");
      continue;
    }
    if (first_fbx.empty()) first_fbx = stem + ".fbx";
    json ref;
    std::ifstream(stem + ".blender.json") >> ref;
    const auto t0 = std::chrono::steady_clock::now();
    auto fbx = meo::read_fbx_file(stem + ".fbx");
    const double read_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (!fbx.ok()) {
      fail(k.rig + " (" + k.label + "): " + fbx.status().message());
      continue;
    }
    const meo::Motion& m = *fbx;
    if (m.frame_count() != static_cast<int>(ref["frames"].size())) {
      fail(k.rig + " (" + k.label + "): " + std::to_string(m.frame_count()) + " frames read, Blender has " +
           std::to_string(ref["frames"].size()));
      continue;
    }
    if (std::abs(m.fps() - src.fps()) > 1e-6) {
      fail(k.rig + ": fps " + std::to_string(m.fps()) + ", the clip's is " + std::to_string(src.fps()));
    }
    std::vector<int> joint_of;
    bool names_ok = true;
    for (const auto& name : ref["names"]) {
      const int j = m.skeleton().find(name.get<std::string>());
      if (j < 0) {
        fail(k.rig + " (" + k.label + "): bone " + name.get<std::string>() + " is not a joint of the FBX read");
        names_ok = false;
      }
      joint_of.push_back(j);
    }
    if (!names_ok) continue;
    double worst = 0;
    meo::WorldPose pose;
    for (int f = 0; f < m.frame_count(); ++f) {
      meo::compute_world_pose(m, f, &pose);
      const auto& row = ref["frames"][static_cast<size_t>(f)];
      for (size_t b = 0; b < joint_of.size(); ++b) {
        const meo::Vec3 want =
            k.factor * meo::Vec3(row[b][0].get<double>(), row[b][1].get<double>(), row[b][2].get<double>());
        worst = std::max(worst, (pose.positions[static_cast<size_t>(joint_of[b])] - want).norm());
      }
    }
    std::string rig_bvh, rig_fbx;
    const double h_bvh = body_height(src, &rig_bvh);
    // The body height adds a constant 0.12 m crown (docs/CONVENTIONS.md), so a scaled character is
    // compared on its skeleton: scale the motion back first.
    const meo::Motion unscaled = k.factor != 1.0 ? with_skeleton(m, m.skeleton(), k.factor) : m;
    const double h_fbx = body_height(unscaled, &rig_fbx);
    std::printf(
        "%-7s %-46s %2d joints read (%2zu bones), %d frames at %g fps, unit %g m, max error %.4f mm (at Blender's "
        "size), "
        "body height %.4f m (BVH %.4f m, rig %s), read in %.1f ms\n",
        k.rig.c_str(), k.label.c_str(), m.joint_count(), joint_of.size(), m.frame_count(), m.fps(),
        m.source_unit_scale(), worst * 1000 / k.factor, h_fbx, h_bvh, rig_fbx.c_str(), read_ms);
    if (!(worst < 1e-3 * k.factor))
      fail(k.rig + " (" + k.label + "): max error " + std::to_string(worst * 1000) + " mm");
    if (!(std::abs(h_fbx - h_bvh) < 1e-3 && h_fbx > 1.4 && h_fbx < 2.0)) {
      fail(k.rig + " (" + k.label + "): body height " + std::to_string(h_fbx) + " m, the BVH's " +
           std::to_string(h_bvh));
    }
    const std::string want_rig = k.mixamo ? "mixamo" : rig_bvh;
    if (rig_fbx != want_rig) fail(k.rig + " (" + k.label + "): rig detected as " + rig_fbx + ", not " + want_rig);
  }

  // meo's glTF -> Blender's glTF importer -> Blender's FBX exporter -> meo (docs/FORMATS.md,
  // "FBX"). The first kGltfFrames frames of each rig's first clip, every one compared.
  constexpr int kGltfFrames = 240;
  const std::string gltf_script = script.substr(0, script.find_last_of('/') + 1) + "gltf_to_fbx.py";
  for (const std::string rig : {"bandai", "cc", "cmu31", "daz"}) {
    if (!clip_of.count(rig)) {
      fail("no clip of rig " + rig + " in the manifest");
      continue;
    }
    auto bvh = meo::read_bvh_file(clip_of[rig]);
    if (!bvh.ok()) {
      fail(bvh.status().message());
      continue;
    }
    auto src = meo::clip(*bvh, 0, std::min(kGltfFrames, bvh->frame_count()));
    if (!src.ok()) {
      fail(src.status().message());
      continue;
    }
    const std::string stem = work + "/gltf_" + rig;
    if (meo::Status st = meo::write_motion_file(*src, stem + ".glb"); !st.ok()) {
      fail(st.message());
      continue;
    }
    char fps_text[32];
    std::snprintf(fps_text, sizeof fps_text, "%.9g", src->fps());
    const std::string cmd = "'" + blender + "' -b --factory-startup --python-exit-code 1 --python '" + gltf_script +
                            "' -- '" + stem + ".glb' '" + stem + ".fbx' " + fps_text + " > '" + stem +
                            ".blender.log' 2>&1";
    if (run(cmd) != 0) {
      fail(rig + " (meo's glTF): blender failed; see " + stem + ".blender.log");
      continue;
    }
    meo::MotionReadOptions ro;
    ro.sample_fps = src->fps();  // FBX frame f is the clip's frame f (the scene ran at the clip's rate)
    auto fbx = meo::read_fbx_file(stem + ".fbx", ro);
    if (!fbx.ok()) {
      fail(rig + " (meo's glTF): " + fbx.status().message());
      continue;
    }
    const meo::Motion& m = *fbx;
    if (m.frame_count() != src->frame_count()) {
      fail(rig + " (meo's glTF): " + std::to_string(m.frame_count()) + " frames read, the clip has " +
           std::to_string(src->frame_count()));
      continue;
    }
    const meo::Skeleton& ssk = src->skeleton();
    std::vector<int> joint_of;
    std::string unmatched, extra;
    for (int j = 0; j < ssk.joint_count(); ++j) {
      joint_of.push_back(m.skeleton().find(ssk.joint(j).name));
      if (joint_of.back() < 0) unmatched += " " + ssk.joint(j).name;
    }
    for (int j = 0; j < m.joint_count(); ++j)
      if (ssk.find(m.skeleton().joint(j).name) < 0) extra += " " + m.skeleton().joint(j).name;
    if (!unmatched.empty()) {
      fail(rig + " (meo's glTF): joints of the BVH missing from the FBX read:" + unmatched);
      continue;
    }
    double worst = 0;
    int worst_frame = 0, worst_joint = 0;
    meo::WorldPose want, got;
    for (int f = 0; f < m.frame_count(); ++f) {
      meo::compute_world_pose(*src, f, &want);
      meo::compute_world_pose(m, f, &got);
      for (int j = 0; j < ssk.joint_count(); ++j) {
        const double e = (got.positions[static_cast<size_t>(joint_of[static_cast<size_t>(j)])] -
                          want.positions[static_cast<size_t>(j)])
                             .norm();
        if (e > worst) worst = e, worst_frame = f, worst_joint = j;
      }
    }
    std::string rig_bvh, rig_fbx;
    const double h_bvh = body_height(*src, &rig_bvh);
    const double h_fbx = body_height(m, &rig_fbx);
    std::printf(
        "%-7s meo's glTF -> Blender -> FBX: %3d joints (%d matched by name, extra:%s), %d frames at %g fps, max "
        "error %.4f mm (%s, frame %d), body height %.4f m (BVH %.4f m), rig %s\n",
        rig.c_str(), m.joint_count(), ssk.joint_count(), extra.empty() ? " none" : extra.c_str(), m.frame_count(),
        m.fps(), worst * 1000, ssk.joint(worst_joint).name.c_str(), worst_frame, h_fbx, h_bvh, rig_fbx.c_str());
    if (std::abs(m.fps() - src->fps()) > 1e-6)
      fail(rig + " (meo's glTF): fps " + std::to_string(m.fps()) + ", the clip's is " + std::to_string(src->fps()));
    if (!(worst < 1e-3))
      fail(rig + " (meo's glTF): max error " + std::to_string(worst * 1000) + " mm at " + ssk.joint(worst_joint).name +
           ", frame " + std::to_string(worst_frame));
    if (!(std::abs(h_fbx - h_bvh) < 1e-3 && h_fbx > 1.4 && h_fbx < 2.0))
      fail(rig + " (meo's glTF): body height " + std::to_string(h_fbx) + " m, the BVH's " + std::to_string(h_bvh));
    if (rig_fbx != rig_bvh) fail(rig + " (meo's glTF): rig detected as " + rig_fbx + ", not " + rig_bvh);
  }

  // Bad files Blender makes: no animation, and a truncated FBX.
  if (!first_fbx.empty()) {
    const std::string noanim = work + "/noanim";
    const std::string cmd = "'" + blender + "' -b --factory-startup --python '" + script + "' -- '" + work +
                            "/case0_bandai.motion.json' '" + noanim + ".fbx' '" + noanim +
                            ".blender.json' --no-animation > '" + noanim + ".blender.log' 2>&1";
    if (run(cmd) != 0) {
      fail("blender failed to write the FBX without animation; see " + noanim + ".blender.log");
    } else {
      auto r = meo::read_fbx_file(noanim + ".fbx");
      if (r.ok())
        fail(noanim + ".fbx (no animation) was read");
      else if (r.status().message().find(noanim + ".fbx") == std::string::npos ||
               r.status().message().find("no animation") == std::string::npos) {
        fail("the no-animation error does not name the file and the problem: " + r.status().message());
      } else {
        std::cout << "no animation: " << r.status().message() << "\n";
      }
    }
    const std::string nan = work + "/nan";
    const std::string nan_cmd = "'" + blender + "' -b --factory-startup --python '" + script + "' -- '" + work +
                                "/case0_bandai.motion.json' '" + nan + ".fbx' '" + nan +
                                ".blender.json' --nan-key > '" + nan + ".blender.log' 2>&1";
    if (run(nan_cmd) != 0) {
      fail("blender failed to write the FBX with a NaN key; see " + nan + ".blender.log");
    } else {
      auto r = meo::read_fbx_file(nan + ".fbx");
      if (r.ok()) {
        meo::WorldPose pose;
        bool finite = true;
        for (int f = 0; f < r->frame_count(); ++f) {
          meo::compute_world_pose(*r, f, &pose);
          for (const auto& p : pose.positions) finite = finite && p.allFinite();
        }
        if (!finite)
          fail(nan + ".fbx: a NaN key was read into the motion");
        else
          std::cout << "NaN key: Blender did not write it (the motion read is finite)\n";
      } else if (r.status().message().find(nan + ".fbx") == std::string::npos ||
                 r.status().message().find("not finite") == std::string::npos) {
        fail("the NaN-key error does not name the file and the problem: " + r.status().message());
      } else {
        std::cout << "NaN key: " << r.status().message() << "\n";
      }
    }
    std::ifstream in(first_fbx, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (double part : {0.5, 0.9}) {
      const std::string cut = work + "/truncated" + std::to_string(static_cast<int>(part * 100)) + ".fbx";
      std::ofstream(cut, std::ios::binary) << bytes.substr(0, static_cast<size_t>(bytes.size() * part));
      auto r = meo::read_fbx_file(cut);
      if (r.ok())
        fail(cut + " (truncated) was read");
      else if (r.status().message().find(cut) == std::string::npos) {
        fail("the truncated-file error does not name the file: " + r.status().message());
      } else {
        std::cout << "truncated to " << part * 100 << "%: " << r.status().message() << "\n";
      }
    }
  }
  if (failures) {
    std::cerr << failures << " failure(s)\n";
    return 1;
  }
  std::cout << "fbx blender test: ok\n";
  return 0;
}
