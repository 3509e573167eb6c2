// The window, the panel and the input of `sinew view`. Everything it does to the character goes
// through Session (session.hpp), which the tests drive without a window.
#include "viewer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include <glm/gtc/quaternion.hpp>

#include "headless.hpp"
#include "session.hpp"
#include "sinew/render/renderer.hpp"
#include "sinew/io/file.hpp"
#include "sinew/io/xml.hpp"

namespace sinew::viewer {
namespace {

constexpr const char* kHelp =
    "Mouse\n"
    "  left drag          orbit              right or middle drag   pan\n"
    "  wheel              zoom               left click             select a muscle\n"
    "Keys\n"
    "  C (hold)           contract the selected muscle; let go to release it\n"
    "  T                  physics on / off   B                      throw a ball at the cursor\n"
    "  Ctrl + left drag   pull a limb with a spring (physics)\n"
    "  X                  relax all (release every muscle)\n"
    "  Space              play / pause       Left / Right           step 1/30 s back / on\n"
    "  L                  loop on / off      [ / ]                  slower / faster\n"
    "  A / D, W / S       orbit left / right, up / down           + / -   zoom in / out\n"
    "  F                  frame the body     R                      reset the view\n"
    "  1-6                layers: muscles, bones, joints, tendons, grid, shadows\n"
    "  P                  screenshot         Esc                    clear the selection\n"
    "  H or F1            this help          Q                      quit\n";

struct Mouse {
  bool left = false, pan = false, drag = false;  // drag: Ctrl+left holds a limb (physics)
  double x = 0, y = 0, press_x = 0, press_y = 0;
};

struct App {
  GLFWwindow* window = nullptr;
  std::unique_ptr<Session> session;
  std::unique_ptr<Renderer> renderer;
  RenderOptions render;
  OrbitCamera camera, home;
  Mouse mouse;
  bool help = false;
  int contract_key = -1;  // the muscle C holds, or -1
  std::string filter;     // of the muscle list
  int screenshots = 0;
  std::string clip_path, record_path = "recording.xml", message;
  float translate[3] = {0, 0, 0}, euler[3] = {0, 0, 0}, scale = 1;
  double frame_ms = 0;

  void frame_body() {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window, &w, &h);
    const OrbitCamera framed = frame(session->draw_list().bounds, h > 0 ? double(w) / h : 1.0, camera.yaw, camera.pitch);
    camera.target = framed.target;
    camera.distance = framed.distance;
  }

  OrbitCamera::Ray cursor_ray(double x, double y) const {
    int ww = 0, wh = 0, fw = 0, fh = 0;
    glfwGetWindowSize(window, &ww, &wh);
    glfwGetFramebufferSize(window, &fw, &fh);
    return camera.ray(2 * x / std::max(ww, 1) - 1, 1 - 2 * y / std::max(wh, 1), fh > 0 ? double(fw) / fh : 1.0);
  }

  void click(double x, double y) { session->selected = pick_muscle(session->draw_list(), cursor_ray(x, y)); }

  // Where the cursor points on the plane through the grabbed point that faces the camera.
  Vec3 drag_target(double x, double y) const {
    const OrbitCamera::Ray ray = cursor_ray(x, y);
    const Vec3 p = session->grab_point(), n = glm::normalize(camera.target - camera.eye());
    const double along = glm::dot(p - ray.origin, n) / std::max(1e-9, glm::dot(ray.direction, n));
    return ray.origin + along * ray.direction;
  }

  void throw_ball(double x, double y) {
    const Status st = session->throw_ball(cursor_ray(x, y));
    message = st ? "" : st.errors().front().message;
  }

  Status screenshot(const std::string& path) {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window, &w, &h);
    std::vector<std::uint8_t> rows(static_cast<std::size_t>(w) * h * 3), flipped(rows.size());
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(GL_BACK);
    glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, rows.data());
    const std::size_t stride = static_cast<std::size_t>(w) * 3;
    for (int y = 0; y < h; ++y) std::copy_n(&rows[(h - 1 - y) * stride], stride, &flipped[y * stride]);
    return cli::write_png(path, w, h, flipped);
  }

  void apply_body() {
    BodyTransform body;
    body.translation = Vec3(translate[0], translate[1], translate[2]);
    body.rotation = glm::normalize(Quat(Vec3(euler[0], euler[1], euler[2]) * kDegToRad));
    body.scale = std::max(1e-3, double(scale));
    message = session->set_body(body) ? "" : "the body transform was refused";
  }

  void panel();
  void muscle_panel();  // the panel's muscle list, sliders and selection
  void overlay();
};

void App::panel() {
  Session& s = *session;
  const Rig& rig = s.rig();
  const ImVec2 screen = ImGui::GetMainViewport()->Size;
  ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(std::min(360.0f, 0.3f * screen.x), screen.y - 16), ImGuiCond_FirstUseEver);
  ImGui::Begin("sinew");
  ImGui::TextWrapped("%s (%s)", rig.name.c_str(), s.model_path().c_str());
  if (!s.errors().empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.85f, 0.15f, 0.1f, 1));
    ImGui::TextWrapped("The file on disk is broken; the last good version keeps running:");
    for (const Diagnostic& d : s.errors()) ImGui::TextWrapped("%s", format(d).c_str());
    ImGui::PopStyleColor();
  }
  if (!message.empty()) ImGui::TextWrapped("%s", message.c_str());
  if (!s.notice().empty()) ImGui::TextWrapped("%s", s.notice().c_str());

  if (ImGui::CollapsingHeader("Clip", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::InputText("##clip", &clip_path);
    ImGui::SameLine();
    if (ImGui::Button("Open")) {
      const Status st = s.open_clip(clip_path);
      message = st ? "" : "could not open the clip; see the errors above";
    }
    if (const Clip* clip = s.clip()) {
      if (ImGui::Button(s.playing ? "Pause" : "Play")) s.playing = !s.playing;
      ImGui::SameLine();
      ImGui::Checkbox("Loop", &s.loop);
      ImGui::SameLine();
      float speed = static_cast<float>(s.speed);
      ImGui::SetNextItemWidth(120);
      if (ImGui::SliderFloat("Speed", &speed, 0.05f, 8.0f, "%.2fx", ImGuiSliderFlags_Logarithmic)) s.speed = speed;
      float t = static_cast<float>(s.time());
      if (ImGui::SliderFloat("Time", &t, 0.0f, static_cast<float>(clip->duration), "%.3f s")) s.seek(t);
      if (ImGui::TreeNode("Tracks")) {
        for (int k = 0; k < clip->track_count(); ++k) {
          const int m = clip->track_muscle[k];
          ImGui::Text("%-16s %.3f%s", rig.muscle_id[m].c_str(), sample_track(*clip, k, clip_time(*clip, s.time())),
                      s.skeleton().overridden(m) ? "  (held by a slider)" : "");
        }
        ImGui::TreePop();
      }
    } else {
      ImGui::TextDisabled("no clip: open an animation XML file");
    }
  }

  muscle_panel();

  if (ImGui::CollapsingHeader("Physics", ImGuiTreeNodeFlags_DefaultOpen)) {
    bool on = s.physics();
    if (ImGui::Checkbox("ragdoll physics (T)", &on)) {
      const Status st = s.set_physics(on);
      message = st ? "" : st.errors().front().message;
    }
    float tone = static_cast<float>(s.tone());
    ImGui::SetNextItemWidth(150);
    if (ImGui::SliderFloat("tone", &tone, 0.0f, 1.0f, "%.2f")) (void)s.set_tone(tone, 0.0);
    if (ImGui::Button("Go limp")) (void)s.set_tone(0.0, 1.0);
    ImGui::SameLine();
    if (ImGui::Button("Recover")) (void)s.set_tone(1.0, 1.0);
    if (s.physics()) {
      ImGui::TextDisabled("B throws a ball; Ctrl + drag pulls a limb");
      if (s.world()->asleep(0)) ImGui::TextDisabled("asleep (still)");
    }
  }

  if (ImGui::CollapsingHeader("Record")) {
    ImGui::InputText("file", &record_path);
    if (!s.recorder.active()) {
      if (ImGui::Button("Start recording")) s.start_recording();
      if (!s.notice().empty()) {
        ImGui::SameLine();
        if (ImGui::Button("Save the stopped take")) {
          const Status st = s.save_recording(record_path);
          message = st ? "saved " + record_path : format(st.errors().front());
        }
      }
    } else {
      ImGui::Text("recording: %.2f s", s.recorder.duration());
      if (ImGui::Button("Stop and save")) {
        const Status st = s.save_recording(record_path);
        message = st ? "saved " + record_path : format(st.errors().front());
      }
    }
  }

  if (ImGui::CollapsingHeader("Body")) {
    bool changed = ImGui::DragFloat3("translate", translate, 0.01f);
    changed |= ImGui::DragFloat3("rotate (deg)", euler, 0.5f);
    changed |= ImGui::DragFloat("scale", &scale, 0.01f, 0.01f, 100.0f);
    if (changed) apply_body();
  }

  if (ImGui::CollapsingHeader("View")) {
    ImGui::Checkbox("muscles", &render.layers.muscles);
    ImGui::SameLine();
    ImGui::Checkbox("bones", &render.layers.bones);
    ImGui::SameLine();
    ImGui::Checkbox("joints", &render.layers.joints);
    ImGui::Checkbox("tendons", &render.layers.tendons);
    ImGui::SameLine();
    ImGui::Checkbox("grid", &render.layers.grid);
    ImGui::SameLine();
    ImGui::Checkbox("shadows", &render.layers.shadows);
    if (ImGui::Button("Frame (F)")) frame_body();
    ImGui::SameLine();
    if (ImGui::Button("Reset view (R)")) camera = home;
    ImGui::SameLine();
    if (ImGui::Button("Help (H)")) help = !help;
  }
  ImGui::End();
}

// The selected muscle's joint: each degree of freedom with its world axis, angle and limits, and
// the cone (drawn as an outline, cone_guides()).
void joint_panel(const Rig& rig, const JointView& j) {
  if (j.bone < 0) return;
  ImGui::TextWrapped("joint %s on %s: %d degree%s of freedom", rig.bone_id[j.bone].c_str(),
                     j.parent >= 0 ? rig.bone_id[j.parent].c_str() : "(root)", static_cast<int>(j.dofs.size()),
                     j.dofs.size() == 1 ? "" : "s");
  static const char* kKinds[] = {"bend", "swing", "twist"};
  for (const DofView& d : j.dofs) {
    ImGui::BulletText("%s", rig.tendon_id[d.tendon].c_str());
    ImGui::Indent();
    ImGui::TextWrapped("%s %.1f deg in [%.0f, %.0f] (%s), axis (%.2f %.2f %.2f)", kKinds[static_cast<int>(d.kind)],
                       d.angle, d.min, d.max, d.kind == DofKind::bend ? "joint angle" : "turn from rest", d.axis.x,
                       d.axis.y, d.axis.z);
    ImGui::Unindent();
  }
  if (j.cone) ImGui::TextWrapped("cone %.0f deg (the blue outline): swing %.1f deg", *j.cone, j.swing);
}

void App::muscle_panel() {
  Session& s = *session;
  const Rig& rig = s.rig();
  if (ImGui::CollapsingHeader("Muscles", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::SetNextItemWidth(180);
    ImGui::InputTextWithHint("##filter", "filter by name", &filter);
    ImGui::SameLine();
    if (ImGui::Button("Relax all")) s.relax_all();
    if (s.selected >= 0) {
      const int m = s.selected, t = rig.muscle_tendon[m];
      ImGui::Separator();
      ImGui::Text("selected: %s", rig.muscle_id[m].c_str());
      ImGui::Text("bone %s, tendon %s, %s", rig.bone_id[rig.muscle_bone[m]].c_str(), rig.tendon_id[t].c_str(),
                  rig.muscle_sign[m] > 0 ? "flexor" : "extensor");
      ImGui::Text("command %.3f%s, activation %.3f", s.skeleton().state().command[m],
                  s.skeleton().overridden(m) ? " (held)" : "", s.skeleton().state().activation[m]);
      joint_panel(rig, s.selected_joint());
      ImGui::Separator();
    }
    ImGui::BeginChild("muscle list", ImVec2(0, 240), true);
    for (int m = 0; m < rig.muscle_count(); ++m) {
      const std::string& id = rig.muscle_id[m];
      if (!filter.empty() && id.find(filter) == std::string::npos) continue;
      ImGui::PushID(m);
      const bool held = s.skeleton().overridden(m);
      float c = static_cast<float>(held ? s.skeleton().override_value(m) : s.skeleton().state().command[m]);
      if (ImGui::RadioButton("##sel", s.selected == m)) s.selected = m;
      ImGui::SameLine();
      ImGui::SetNextItemWidth(150);
      if (ImGui::SliderFloat(id.c_str(), &c, 0.0f, 1.0f, "%.2f")) s.set_command(m, c);
      if (held) {
        ImGui::SameLine();
        if (ImGui::SmallButton("release")) s.release(m);
      }
      ImGui::PopID();
    }
    ImGui::EndChild();
  }
}

void App::overlay() {
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(vp->Size.x - 8, 8), ImGuiCond_Always, ImVec2(1, 0));
  ImGui::SetNextWindowBgAlpha(0.4f);
  ImGui::Begin("frame time", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoInputs |
                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav);
  ImGui::Text("%.1f ms  t = %.2f s%s", frame_ms, session->time(), session->recorder.active() ? "  REC" : "");
  ImGui::End();
  if (help) {
    ImGui::SetNextWindowPos(ImVec2(vp->Size.x * 0.5f, vp->Size.y * 0.5f), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ImGui::Begin("Keys and mouse (H to close)", &help, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings);
    ImGui::TextUnformatted(kHelp);
    ImGui::End();
  }
}

void on_key(GLFWwindow* w, int key, int scancode, int action, int mods) {
  ImGui_ImplGlfw_KeyCallback(w, key, scancode, action, mods);
  App& app = *static_cast<App*>(glfwGetWindowUserPointer(w));
  Session& s = *app.session;
  // C lets go of the muscle it took, whatever is selected or focused by then.
  if (key == GLFW_KEY_C && action == GLFW_RELEASE && app.contract_key >= 0) {
    s.release(app.contract_key);
    app.contract_key = -1;
    return;
  }
  if (ImGui::GetIO().WantCaptureKeyboard) return;
  if (key == GLFW_KEY_C) {
    if (action == GLFW_PRESS && s.selected >= 0) {
      s.set_command(s.selected, 1.0);
      app.contract_key = s.selected;
    }
    return;
  }
  // Held keys repeat only what moves by steps: seeking, orbiting, zooming.
  const bool stepping = key == GLFW_KEY_LEFT || key == GLFW_KEY_RIGHT || key == GLFW_KEY_A || key == GLFW_KEY_D ||
                        key == GLFW_KEY_W || key == GLFW_KEY_S || key == GLFW_KEY_EQUAL || key == GLFW_KEY_MINUS ||
                        key == GLFW_KEY_KP_ADD || key == GLFW_KEY_KP_SUBTRACT;
  if (action != GLFW_PRESS && !(action == GLFW_REPEAT && stepping)) return;
  RenderLayers& l = app.render.layers;
  switch (key) {
    case GLFW_KEY_X: s.relax_all(); break;
    case GLFW_KEY_T: {
      const Status st = s.set_physics(!s.physics());
      app.message = st ? "" : st.errors().front().message;
      break;
    }
    case GLFW_KEY_B: app.throw_ball(app.mouse.x, app.mouse.y); break;
    case GLFW_KEY_SPACE: s.playing = !s.playing; break;
    case GLFW_KEY_LEFT: s.seek(s.time() - 1.0 / 30); break;
    case GLFW_KEY_RIGHT: s.seek(s.time() + 1.0 / 30); break;
    case GLFW_KEY_L: s.loop = !s.loop; break;
    case GLFW_KEY_LEFT_BRACKET: s.speed = std::max(0.05, s.speed / 1.25); break;
    case GLFW_KEY_RIGHT_BRACKET: s.speed = std::min(8.0, s.speed * 1.25); break;
    case GLFW_KEY_A: app.camera.yaw -= 5; break;
    case GLFW_KEY_D: app.camera.yaw += 5; break;
    case GLFW_KEY_W: app.camera.pitch = std::min(89.0, app.camera.pitch + 5); break;
    case GLFW_KEY_S: app.camera.pitch = std::max(-89.0, app.camera.pitch - 5); break;
    case GLFW_KEY_EQUAL:
    case GLFW_KEY_KP_ADD: app.camera.distance /= 1.1; break;
    case GLFW_KEY_MINUS:
    case GLFW_KEY_KP_SUBTRACT: app.camera.distance *= 1.1; break;
    case GLFW_KEY_F: app.frame_body(); break;
    case GLFW_KEY_R: app.camera = app.home; break;
    case GLFW_KEY_1: l.muscles = !l.muscles; break;
    case GLFW_KEY_2: l.bones = !l.bones; break;
    case GLFW_KEY_3: l.joints = !l.joints; break;
    case GLFW_KEY_4: l.tendons = !l.tendons; break;
    case GLFW_KEY_5: l.grid = !l.grid; break;
    case GLFW_KEY_6: l.shadows = !l.shadows; break;
    case GLFW_KEY_P: {
      const std::string path = "sinew-screenshot-" + std::to_string(++app.screenshots) + ".png";
      const Status st = app.screenshot(path);
      app.message = st ? "saved " + path : format(st.errors().front());
      break;
    }
    case GLFW_KEY_ESCAPE: s.selected = -1; break;
    case GLFW_KEY_H:
    case GLFW_KEY_F1: app.help = !app.help; break;
    case GLFW_KEY_Q: glfwSetWindowShouldClose(w, GLFW_TRUE); break;
    default: break;
  }
}

void on_button(GLFWwindow* w, int button, int action, int mods) {
  ImGui_ImplGlfw_MouseButtonCallback(w, button, action, mods);
  App& app = *static_cast<App*>(glfwGetWindowUserPointer(w));
  if (action == GLFW_PRESS && ImGui::GetIO().WantCaptureMouse) return;
  Mouse& m = app.mouse;
  if (button == GLFW_MOUSE_BUTTON_LEFT && action == GLFW_PRESS && (mods & GLFW_MOD_CONTROL) != 0 &&
      app.session->physics() && app.session->grab(app.cursor_ray(m.x, m.y)) >= 0) {
    m.drag = true;
    return;
  }
  if (button == GLFW_MOUSE_BUTTON_LEFT && action == GLFW_RELEASE && m.drag) {
    app.session->let_go();
    m.drag = false;
    return;
  }
  if (button == GLFW_MOUSE_BUTTON_LEFT) {
    if (action == GLFW_PRESS) {
      m.left = true;
      m.press_x = m.x;
      m.press_y = m.y;
    } else if (m.left) {
      m.left = false;
      if (std::hypot(m.x - m.press_x, m.y - m.press_y) < 4) app.click(m.x, m.y);  // a click, not a drag
    }
  } else if (button == GLFW_MOUSE_BUTTON_RIGHT || button == GLFW_MOUSE_BUTTON_MIDDLE) {
    m.pan = action == GLFW_PRESS;
  }
}

void on_cursor(GLFWwindow* w, double x, double y) {
  App& app = *static_cast<App*>(glfwGetWindowUserPointer(w));
  Mouse& m = app.mouse;
  const double dx = x - m.x, dy = y - m.y;
  m.x = x, m.y = y;
  OrbitCamera& c = app.camera;
  if (m.drag) {
    app.session->drag_to(app.drag_target(x, y));
  } else if (m.left) {
    c.yaw -= 0.3 * dx;
    c.pitch = std::clamp(c.pitch + 0.3 * dy, -89.0, 89.0);
  } else if (m.pan) {
    int wh = 0, ww = 0;
    glfwGetWindowSize(w, &ww, &wh);
    const Vec3 forward = glm::normalize(c.target - c.eye());
    const Vec3 right = glm::normalize(glm::cross(forward, Vec3(0, 1, 0))), up = glm::cross(right, forward);
    const double per_pixel = 2 * c.distance * std::tan(0.5 * c.fov_y * kDegToRad) / std::max(wh, 1);
    c.target += per_pixel * (-dx * right + dy * up);
  }
}

void on_scroll(GLFWwindow* w, double dx, double dy) {
  ImGui_ImplGlfw_ScrollCallback(w, dx, dy);
  App& app = *static_cast<App*>(glfwGetWindowUserPointer(w));
  if (ImGui::GetIO().WantCaptureMouse) return;
  app.camera.distance = std::clamp(app.camera.distance * std::pow(0.9, dy), 1e-3, 1e6);
}

void print(const Diagnostics& d) {
  for (const Diagnostic& e : d) std::fprintf(stderr, "%s\n", (e.file.empty() ? "sinew: " + format(e) : format(e)).c_str());
}

int fail(const Diagnostics& d) {
  print(d);
  return 2;
}

// The script of o.script read and checked (none when o.script is empty), with a warning for each
// step after the last of --frames.
Result<std::vector<ScriptStep>> read_script(const ViewerOptions& o) {
  if (o.script.empty()) return std::vector<ScriptStep>{};
  Result<std::string> text = read_text_file(o.script);
  if (!text) return text.errors();
  Result<std::vector<ScriptStep>> steps = parse_script(text.value(), o.script);
  if (!steps) return steps;
  for (const ScriptStep& st : steps.value()) {
    if (o.frames > 0 && st.frame >= o.frames) {
      std::fprintf(stderr, "%s:%d:%d: warning: frame %lld comes after the last of --frames %lld; it will not run\n",
                   o.script.c_str(), st.loc.line, st.loc.column, st.frame, o.frames);
    }
  }
  return steps;
}

// Runs one script step at frame: the window's own (click, throw, screenshot, queued into shots,
// quit) here, the rest through the session. The exit status it calls for: 0, or 2 for a step
// that failed (reported, and quit set).
int run_step(App& app, const ScriptStep& st, long long frame, const std::string& script,
             std::vector<std::string>& shots, bool& quit) {
  using Action = ScriptStep::Action;
  if (st.action == Action::click) {
    app.click(st.x, st.y);
    const int m = app.session->selected;
    std::fprintf(stderr, "sinew view: frame %lld: click %g %g selects %s\n", frame, st.x, st.y,
                 m >= 0 ? app.session->rig().muscle_id[m].c_str() : "nothing");
  } else if (st.action == Action::throw_ball) {
    app.throw_ball(st.x, st.y);
    if (!app.message.empty()) {
      std::fprintf(stderr, "%s:%d:%d: error: %s\n", script.c_str(), st.loc.line, st.loc.column, app.message.c_str());
      quit = true;
      return 2;
    }
  } else if (st.action == Action::screenshot) {
    shots.push_back(st.file);
  } else if (st.action == Action::quit) {
    quit = true;
  } else if (Status r = app.session->apply(st); !r) {
    Diagnostic d = r.errors().front();
    if (d.file.empty() && d.loc.line > 0) d.file = script;
    print({d});
    quit = true;
    return 2;
  }
  return 0;
}

// An OpenGL 3.3 core window, multisampled where the display offers it; null when none opens.
GLFWwindow* create_window(const ViewerOptions& o, const std::string& title) {
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_SAMPLES, 4);
  GLFWwindow* window = glfwCreateWindow(o.width, o.height, title.c_str(), nullptr, nullptr);
  if (window == nullptr) {
    glfwWindowHint(GLFW_SAMPLES, 0);  // some X servers offer no multisampled visual
    window = glfwCreateWindow(o.width, o.height, title.c_str(), nullptr, nullptr);
  }
  return window;
}

}  // namespace

int run_viewer(const ViewerOptions& o) {
  // Everything that can be checked without a window first: the files and the script.
  Result<std::unique_ptr<Session>> opened = Session::open(o.model, o.clip);
  if (!opened) return fail(opened.errors());
  Result<std::vector<ScriptStep>> read = read_script(o);
  if (!read) return fail(read.errors());
  const std::vector<ScriptStep>& script = read.value();
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  const bool has_display = (display != nullptr && *display != '\0') || (wayland != nullptr && *wayland != '\0');
  if (!has_display || !glfwInit()) {
    std::fprintf(stderr, "sinew: error: no display to open a window on%s; run it on a desktop or under "
                         "xvfb-run, or draw without a window: sinew render MODEL.xml -o out.png\n",
                 has_display ? " (GLFW could not start)" : " (DISPLAY is not set)");
    return 1;
  }
  App app;
  app.session = std::move(opened.value());
  app.clip_path = o.clip;
  app.window = create_window(o, "sinew view: " + app.session->rig().name);
  if (app.window == nullptr) {
    std::fprintf(stderr, "sinew: error: could not open an OpenGL 3.3 window here; draw without one: "
                         "sinew render MODEL.xml -o out.png\n");
    glfwTerminate();
    return 1;
  }
  glfwMakeContextCurrent(app.window);
  glfwSwapInterval(1);
  glfwSetWindowUserPointer(app.window, &app);
  int status = 0;
  {
    Result<std::unique_ptr<Renderer>> renderer = Renderer::create();
    if (!renderer) {
      print(renderer.errors());
      glfwDestroyWindow(app.window);
      glfwTerminate();
      return 1;
    }
    app.renderer = std::move(renderer.value());
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini left in the user's folder
    ImGui::StyleColorsLight();
    ImGui_ImplGlfw_InitForOpenGL(app.window, false);
    ImGui_ImplOpenGL3_Init("#version 330");
    glfwSetKeyCallback(app.window, on_key);
    glfwSetMouseButtonCallback(app.window, on_button);
    glfwSetCursorPosCallback(app.window, on_cursor);
    glfwSetScrollCallback(app.window, on_scroll);
    glfwSetCharCallback(app.window, ImGui_ImplGlfw_CharCallback);
    glfwSetWindowFocusCallback(app.window, ImGui_ImplGlfw_WindowFocusCallback);
    glfwSetCursorEnterCallback(app.window, ImGui_ImplGlfw_CursorEnterCallback);

    int fw = 0, fh = 0;
    glfwGetFramebufferSize(app.window, &fw, &fh);
    app.home = frame(app.session->draw_list().bounds, fh > 0 ? double(fw) / fh : 1.0);
    app.camera = app.home;
    std::fprintf(stderr, "sinew view: %s%s%s; H shows the keys\n", o.model.c_str(), o.clip.empty() ? "" : " playing ",
                 o.clip.c_str());

    // A scripted run steps exactly 1/60 s a frame, so it does the same every time.
    const bool scripted = o.frames > 0 || !script.empty();
    std::size_t next = 0;
    auto last = std::chrono::steady_clock::now(), last_poll = last;
    for (long long frame = 0; !glfwWindowShouldClose(app.window) && (o.frames == 0 || frame < o.frames); ++frame) {
      glfwPollEvents();
      const auto now = std::chrono::steady_clock::now();
      const double dt = scripted ? 1.0 / 60 : std::min(0.1, std::chrono::duration<double>(now - last).count());
      app.frame_ms = 1000 * std::chrono::duration<double>(now - last).count();
      last = now;
      if (scripted ? frame % 15 == 0 : now - last_poll > std::chrono::milliseconds(250)) {
        app.session->poll_files();
        last_poll = now;
      }
      std::vector<std::string> shots;
      bool quit = false;
      for (; next < script.size() && script[next].frame <= frame; ++next) {
        status = std::max(status, run_step(app, script[next], frame, o.script, shots, quit));
      }
      app.session->step(dt);

      glfwGetFramebufferSize(app.window, &fw, &fh);
      if (fw > 0 && fh > 0) {
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        cone_guides(app.session->selected_joint(), app.render.guides);
        app.renderer->draw(app.session->draw_list(), app.camera, fw, fh, app.render);
      }
      ImGui_ImplOpenGL3_NewFrame();
      ImGui_ImplGlfw_NewFrame();
      ImGui::NewFrame();
      app.panel();
      app.overlay();
      ImGui::Render();
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
      for (const std::string& path : shots) {
        if (Status r = app.screenshot(path); !r) {
          print(r.errors());
          status = 1;
        }
      }
      glfwSwapBuffers(app.window);
      if (quit) break;
    }
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    app.renderer.reset();
  }
  glfwDestroyWindow(app.window);
  glfwTerminate();
  return status;
}

}  // namespace sinew::viewer
