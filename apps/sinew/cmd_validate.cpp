// sinew validate FILE... [--skeleton FILE]: checks skeletons and clips, reporting every error.
#include <cstdio>

#include "cli.hpp"
#include "sinew/xml.hpp"

namespace sinew::cli {
namespace {

struct ValidateArgs {
  std::vector<std::string> files;
  std::string skeleton;
};

// Checks one file; prints "ok ..." or its diagnostics. Returns whether it is valid.
bool validate_file(const std::string& path, const Rig* rig, const std::string& rig_path) {
  Result<std::string> text = read_text_file(path);
  if (!text) {
    print_diagnostics(text.errors());
    return false;
  }
  Result<std::string> root = xml_root_name(text.value(), path);
  if (!root) {
    print_diagnostics(root.errors());
    return false;
  }
  if (root.value() == "skeleton") {
    Result<SkeletonDesc> desc = parse_skeleton_xml(text.value(), path);
    if (!desc) {
      print_diagnostics(desc.errors());
      return false;
    }
    Result<std::shared_ptr<const Rig>> r = compile(desc.value());
    if (!r) {
      print_diagnostics(r.errors());
      return false;
    }
    const Rig& rig_ok = *r.value();
    std::printf("ok %s: skeleton '%s', %s, %s, %s\n", path.c_str(), rig_ok.name.c_str(),
                count(rig_ok.bone_count(), "bone").c_str(), count(rig_ok.tendon_count(), "tendon").c_str(),
                count(rig_ok.muscle_count(), "muscle").c_str());
    return true;
  }
  if (root.value() == "animation") {
    Result<ClipDesc> desc = parse_clip_xml(text.value(), path);
    if (!desc) {
      print_diagnostics(desc.errors());
      return false;
    }
    std::size_t keys = 0;
    for (const TrackDesc& t : desc.value().tracks) keys += t.keys.size();
    if (rig != nullptr) {
      Result<std::shared_ptr<const Clip>> clip = compile_clip(desc.value(), *rig);
      if (!clip) {
        print_diagnostics(clip.errors());
        return false;
      }
      std::printf("ok %s: animation '%s', %s, %s, %g s%s, against %s\n", path.c_str(),
                  clip.value()->name.c_str(), count(clip.value()->track_count(), "track").c_str(),
                  count(static_cast<long long>(keys), "key").c_str(), clip.value()->duration,
                  clip.value()->loop ? ", loops" : "", rig_path.c_str());
      return true;
    }
    const Diagnostics errors = check_clip(desc.value());
    if (!errors.empty()) {
      print_diagnostics(errors);
      return false;
    }
    std::printf("ok %s: animation '%s', %s, %s (muscle ids not checked: pass --skeleton FILE)\n",
                path.c_str(), desc.value().name.value.c_str(),
                count(static_cast<long long>(desc.value().tracks.size()), "track").c_str(),
                count(static_cast<long long>(keys), "key").c_str());
    return true;
  }
  print_diagnostics({{path, {}, "root element <" + root.value() +
                                    "> is neither <skeleton> nor <animation>"}});
  return false;
}

}  // namespace

Runner add_validate(CLI::App& app) {
  auto args = std::make_shared<ValidateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "validate",
      "Check skeleton and animation files; prints one 'ok' line a valid file with its counts and "
      "every error found in the others. Exit 0 when all are valid, 2 otherwise.");
  cmd->add_option("files", args->files, "Skeleton or animation XML files")->required();
  cmd->add_option("--skeleton", args->skeleton,
                  "Skeleton to check clips' muscle ids against");
  return [args] {
    std::shared_ptr<const Rig> rig;
    if (!args->skeleton.empty()) rig = load_rig_or_throw(args->skeleton);
    bool all_ok = true;
    for (const std::string& f : args->files) all_ok &= validate_file(f, rig.get(), args->skeleton);
    return all_ok ? kExitOk : kExitBadInput;
  };
}

}  // namespace sinew::cli
