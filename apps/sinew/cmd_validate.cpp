// sinew validate FILE... [--skeleton FILE]: checks skeletons, clips and scenes, reporting every
// error.
#include <cstdio>
#include <filesystem>

#include "cli.hpp"
#include "render_scene.hpp"
#include "sinew/io/file.hpp"
#include "sinew/io/scene.hpp"
#include "sinew/io/xml.hpp"

namespace sinew::cli {
namespace {

struct ValidateArgs {
  std::vector<std::string> files;
  std::string skeleton;
  CLI::Option* skeleton_option = nullptr;
};

std::size_t key_count(const std::vector<TrackDesc>& tracks) {
  std::size_t n = 0;
  for (const TrackDesc& t : tracks) n += t.keys.size();
  return n;
}

// Checks one file; prints "ok ..." or its diagnostics. Returns whether it is valid.
bool validate_file(const std::string& path, const Rig* rig, const std::string& rig_path) {
  Result<std::string> text = read_text_file(path);
  if (!text) {
    print_diagnostics(text.errors());
    return false;
  }
  if (is_scene_text(text.value())) {
    // The scene reader loads the models and clips it names: their errors come at their own files.
    Result<std::unique_ptr<Scene>> scene =
        parse_scene(text.value(), path, std::filesystem::path(path).parent_path().string());
    if (!scene) {
      print_diagnostics(scene.errors());
      return false;
    }
    const Scene& sc = *scene.value();
    std::printf("ok %s: scene '%s', %s, %s\n", path.c_str(), escape_controls(sc.name).c_str(),
                count(static_cast<long long>(sc.character_id.size()), "character").c_str(),
                count(static_cast<long long>(sc.projectile_id.size()), "projectile").c_str());
    return true;
  }
  Result<CheckedXml> checked = check_xml(text.value(), path, rig);
  if (!checked) {
    print_diagnostics(checked.errors());
    return false;
  }
  if (const auto& r = checked->rig) {
    std::printf("ok %s: skeleton '%s', %s, %s, %s\n", path.c_str(), escape_controls(r->name).c_str(),
                count(r->bone_count(), "bone").c_str(), count(r->tendon_count(), "tendon").c_str(),
                count(r->muscle_count(), "muscle").c_str());
  } else if (const auto& c = checked->bound) {
    std::printf("ok %s: animation '%s', %s, %s, %g s%s, against %s\n", path.c_str(),
                escape_controls(c->name).c_str(), count(c->track_count(), "track").c_str(),
                count(static_cast<long long>(c->key_time.size()), "key").c_str(), c->duration,
                c->loop ? ", loops" : "", rig_path.c_str());
  } else {
    const ClipDesc& d = *checked->clip;
    std::printf("ok %s: animation '%s', %s, %s (muscle ids not checked: pass --skeleton FILE)\n",
                path.c_str(), escape_controls(d.name.value).c_str(),
                count(static_cast<long long>(d.tracks.size()), "track").c_str(),
                count(static_cast<long long>(key_count(d.tracks)), "key").c_str());
  }
  return true;
}

}  // namespace

Runner add_validate(CLI::App& app) {
  auto args = std::make_shared<ValidateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "validate",
      "Check skeleton, animation and scene files: prints an 'ok' line with its counts for each "
      "valid file, and every error found in the others. A scene is checked with the model and "
      "clip files it names, each error at its own file's line and column. Exit 0 when all are "
      "valid, 2 when any is not.");
  cmd->add_option("files", args->files, "Skeleton, animation or scene XML files")->required()->type_name("FILE");
  args->skeleton_option =
      cmd->add_option("--skeleton", args->skeleton,
                      "Skeleton to check the clips' muscle ids against (scenes name their own models)")
          ->type_name("FILE");
  return [args] {
    std::shared_ptr<const Rig> rig;
    if (args->skeleton_option->count() > 0) rig = load_rig_or_throw(args->skeleton);
    bool all_ok = true;
    for (const std::string& f : args->files) all_ok &= validate_file(f, rig.get(), args->skeleton);
    return all_ok ? kExitOk : kExitBadInput;
  };
}

}  // namespace sinew::cli
