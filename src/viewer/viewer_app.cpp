#include "viewer/viewer_app.h"

#include <SDL.h>
#include <imgui.h>
#include <imgui_impl_sdl.h>
#include <imgui_impl_sdlrenderer.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <unordered_set>

#include "experiment/run_output.h"
#include "grid/error.h"
#include "planning/frontier_search.h"
#include "render/image.h"
#include "sim/debug_draw.h"
#include "sim/simulation.h"
#include "strategy/strategy.h"
#include "viewer/sdl_debug_draw.h"
#include "viewer/sim_pacer.h"
#include "viewer/view_transform.h"

namespace exsim {

namespace {

using Clock = std::chrono::steady_clock;

double secondsBetween(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

constexpr float kPanelWidth_px = 310.0f;
// Frames are paced to about 60 per second; at full speed the simulation gets most of each.
constexpr double kFramePeriod_s = 1.0 / 60.0;
constexpr double kInteractiveSimBudget_s = 0.025;
// Unattended (--exit-after alone), nobody watches: the simulation gets nearly all the time,
// and the map is recomposed twice a second only.
constexpr double kUnattendedSimBudget_s = 0.25;
constexpr double kComposeMinIntervalUnattended_s = 0.5;
// The map raster is recomposed at most this often (on a big map, the second), and so that
// composing takes at most a quarter of the wall time.
constexpr double kComposeMinIntervalSmall_s = 1.0 / 30.0;
constexpr double kComposeMinIntervalBig_s = 1.0 / 15.0;
constexpr std::size_t kSmallMapCells = std::size_t{1} << 20;
// How often (simulated time) an operator run checks for a valid frontier left.
// Trail points closer than this to the last one are not kept. [m]
constexpr double kTrailStep_m = 0.01;
// The valid-frontier colour of composeMapRaster, for the dots drawn when zoomed out.
constexpr DebugColor kValidFrontierDot{230, 40, 200, 255};

std::optional<ViewerKey> keyFromSdl(SDL_Keycode k) {
  switch (k) {
    case SDLK_UP:
      return ViewerKey::Up;
    case SDLK_DOWN:
      return ViewerKey::Down;
    case SDLK_LEFT:
      return ViewerKey::Left;
    case SDLK_RIGHT:
      return ViewerKey::Right;
    case SDLK_w:
      return ViewerKey::W;
    case SDLK_a:
      return ViewerKey::A;
    case SDLK_s:
      return ViewerKey::S;
    case SDLK_d:
      return ViewerKey::D;
    case SDLK_SPACE:
      return ViewerKey::Space;
    case SDLK_f:
      return ViewerKey::F;
    case SDLK_RETURN:
    case SDLK_KP_ENTER:
      return ViewerKey::Enter;
    default:
      return std::nullopt;
  }
}

// Forwards everything but the raster, which the viewer draws (and times) itself.
class VectorsOnly final : public DebugDraw {
 public:
  explicit VectorsOnly(DebugDraw& to) : to_(to) {}
  void raster(const GridGeometry&, const std::vector<DebugColor>&, std::uint64_t) override {}
  void polyline(const std::vector<Vec2>& p, DebugColor c, float w) override {
    to_.polyline(p, c, w);
  }
  void circle(Vec2 c, double r, DebugColor k, bool filled) override { to_.circle(c, r, k, filled); }
  void points(const std::vector<Vec2>& p, DebugColor c, float s) override { to_.points(p, c, s); }

 private:
  DebugDraw& to_;
};

// SDL, the window, the renderer and ImGui, torn down in reverse order whatever happens.
class SdlSession {
 public:
  SdlSession(int width, int height, const std::string& title) {
    if (SDL_Init(SDL_INIT_VIDEO | SDL_INIT_TIMER) != 0)
      throw InputError(std::string("cannot start SDL video (is DISPLAY set? try xvfb-run): ") +
                       SDL_GetError());
    window_ = SDL_CreateWindow(title.c_str(), SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED, width,
                               height, SDL_WINDOW_RESIZABLE);
    if (!window_) fail("cannot open a window");
    // Any renderer SDL offers (SDL_RENDER_DRIVER picks one), else the software renderer.
    renderer_ = SDL_CreateRenderer(window_, -1, 0);
    if (!renderer_) renderer_ = SDL_CreateRenderer(window_, -1, SDL_RENDERER_SOFTWARE);
    if (!renderer_) fail("cannot create an SDL renderer");
    SDL_RendererInfo info;
    if (SDL_GetRendererInfo(renderer_, &info) == 0) renderer_name_ = info.name;
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini in the user's directory
    ImGui::StyleColorsDark();
    ImGui_ImplSDL2_InitForSDLRenderer(window_);
    ImGui_ImplSDLRenderer_Init(renderer_);
    imgui_ = true;
  }
  ~SdlSession() {
    if (imgui_) {
      ImGui_ImplSDLRenderer_Shutdown();
      ImGui_ImplSDL2_Shutdown();
      ImGui::DestroyContext();
    }
    if (renderer_) SDL_DestroyRenderer(renderer_);
    if (window_) SDL_DestroyWindow(window_);
    SDL_Quit();
  }
  SdlSession(const SdlSession&) = delete;
  SdlSession& operator=(const SdlSession&) = delete;

  SDL_Window* window() const { return window_; }
  SDL_Renderer* renderer() const { return renderer_; }
  const std::string& rendererName() const { return renderer_name_; }

 private:
  [[noreturn]] void fail(const std::string& what) {
    const std::string msg = what + ": " + SDL_GetError();
    if (renderer_) SDL_DestroyRenderer(renderer_);
    if (window_) SDL_DestroyWindow(window_);
    SDL_Quit();
    throw InputError(msg);
  }
  SDL_Window* window_ = nullptr;
  SDL_Renderer* renderer_ = nullptr;
  std::string renderer_name_ = "?";
  bool imgui_ = false;
};

class ViewerApp {
 public:
  explicit ViewerApp(const ViewerOptions& o)
      : o_(o),
        sdl_(o.width, o.height, "exsim view - " + o.world->name + " - " + o.strategy),
        draw_(sdl_.renderer()),
        pacer_(1.0 / o.config.scanner.beamRate()) {
    RecordOptions record;
    record.trajectory = !o.out_dir.empty();
    sim_ = std::make_unique<Simulation>(o.world, o.config, makeStrategy(o.strategy, o.config),
                                        o.start, record);
    manual_ = sim_->strategy().manual();
    if (!o.script.empty()) player_.emplace(o.script);
    speed_ = static_cast<float>(std::clamp(o.speed, 1.0, 1000.0));
    max_speed_ = o.max_speed;
    batch_ = o.exit_after_s >= 0.0;
    unattended_ = o.unattended;
    if (o.layers) {
      layers_ = *o.layers;
    } else {
      layers_.distance_wave = !manual_;
      layers_.grid_path = !manual_;
    }
    // The operator sees only what the robot knows.
    if (manual_) layers_.truth = false;
    trail_.push_back({o.start.x, o.start.y});
  }

  int run() {
    const auto t_start = Clock::now();
    auto t_prev = t_start;
    while (!quit_) {
      // Paused or ended, nothing moves: sleep until an event (or a quarter second), so an
      // idle window costs no CPU on a shared machine.
      if (!batch_ && step_ticks_ == 0 && (paused_ || sim_->status() != RunStatus::Running))
        SDL_WaitEventTimeout(nullptr, 250);
      const auto t_frame = Clock::now();
      const double wall_dt = secondsBetween(t_prev, t_frame);
      t_prev = t_frame;
      pollEvents();
      advance(wall_dt, t_frame);
      const auto t_sim = Clock::now();
      phase_s_[0] += secondsBetween(t_frame, t_sim);
      const bool exit_now = batch_ && (sim_->status() != RunStatus::Running ||
                                       sim_->time() + 1e-9 >= o_.exit_after_s);
      render(exit_now);
      ++frames_;
      work_s_ += secondsBetween(t_frame, Clock::now());
      if (exit_now) break;
      if (!max_speed_) {
        const double spent = secondsBetween(t_frame, Clock::now());
        if (spent < kFramePeriod_s)
          SDL_Delay(static_cast<Uint32>((kFramePeriod_s - spent) * 1000.0));
      }
    }
    if (sim_->status() == RunStatus::Running && !o_.out_dir.empty())
      std::cerr << "exsim view: the run did not end; nothing was written to " << o_.out_dir << "\n";
    if (o_.print_stats) {
      const double wall = secondsBetween(t_start, Clock::now());
      std::fprintf(stderr,
                   "exsim view: %lld frames in %.2f s (%.1f fps), %.1f s simulated (%.1fx real "
                   "time), renderer %s, map %dx%d cells\n"
                   "exsim view: per frame %.2f ms of work: sim %.2f, compose %.2f (%lld times), "
                   "map %.2f, vectors %.2f, panel %.2f, present %.2f\n",
                   static_cast<long long>(frames_), wall, frames_ / std::max(wall, 1e-9),
                   sim_->time(), sim_->time() / std::max(wall, 1e-9), sdl_.rendererName().c_str(),
                   o_.world->truth.geometry().width, o_.world->truth.geometry().height,
                   perFrame_ms(work_s_), perFrame_ms(phase_s_[0]), perFrame_ms(phase_s_[1]),
                   static_cast<long long>(composes_), perFrame_ms(phase_s_[2]),
                   perFrame_ms(phase_s_[3]), perFrame_ms(phase_s_[4]), perFrame_ms(phase_s_[5]));
    }
    return 0;
  }

 private:
  double perFrame_ms(double total_s) const {
    return 1000.0 * total_s / static_cast<double>(std::max<std::int64_t>(1, frames_));
  }

  // --- Input ---------------------------------------------------------------------------

  void pollEvents() {
    SDL_Event e;
    while (SDL_PollEvent(&e)) {
      ImGui_ImplSDL2_ProcessEvent(&e);
      const ImGuiIO& io = ImGui::GetIO();
      switch (e.type) {
        case SDL_QUIT:
          quit_ = true;
          break;
        case SDL_KEYDOWN:
          if (!io.WantCaptureKeyboard && e.key.repeat == 0) keyDown(e.key.keysym.sym);
          break;
        case SDL_KEYUP:
          // A release is never swallowed by the panel: a lost one would leave the robot driving.
          if (manual_) {
            if (const auto k = keyFromSdl(e.key.keysym.sym)) input_.release(*k);
          }
          break;
        case SDL_MOUSEWHEEL:
          if (!io.WantCaptureMouse && e.wheel.y != 0) {
            int mx = 0, my = 0;
            SDL_GetMouseState(&mx, &my);
            view_.zoomAt({static_cast<double>(mx), static_cast<double>(my)},
                         std::pow(1.25, e.wheel.y), min_ppm_, max_ppm_);
          }
          break;
        case SDL_MOUSEBUTTONDOWN:
          if (!io.WantCaptureMouse) dragging_ = true;
          break;
        case SDL_MOUSEBUTTONUP:
          dragging_ = false;
          break;
        case SDL_MOUSEMOTION:
          if (dragging_ && e.motion.state != 0) {
            view_.panPixels(e.motion.xrel, e.motion.yrel);
            follow_ = false;
          }
          break;
        default:
          break;
      }
    }
  }

  void keyDown(SDL_Keycode k) {
    if (k == SDLK_ESCAPE || k == SDLK_q) {
      quit_ = true;
      return;
    }
    if (manual_) {
      if (const auto vk = keyFromSdl(k)) {
        input_.press(*vk);
        return;
      }
    } else {
      if (k == SDLK_SPACE) paused_ = !paused_;
      if (k == SDLK_RIGHT) step_ticks_ = 1;
    }
    switch (k) {
      case SDLK_p:
        paused_ = !paused_;
        break;
      case SDLK_n:
        step_ticks_ = 1;
        break;
      case SDLK_m:
        max_speed_ = !max_speed_;
        break;
      case SDLK_PLUS:
      case SDLK_EQUALS:
      case SDLK_KP_PLUS:
        speed_ = std::min(1000.0f, speed_ * 2.0f);
        break;
      case SDLK_MINUS:
      case SDLK_KP_MINUS:
        speed_ = std::max(1.0f, speed_ / 2.0f);
        break;
      case SDLK_HOME:
        view_initialised_ = false;
        break;
      case SDLK_c:
        follow_ = !follow_;
        break;
      case SDLK_1:
        if (!manual_) toggle(layers_.truth);
        break;
      case SDLK_2:
        toggle(layers_.knowledge);
        break;
      case SDLK_3:
        toggle(layers_.frontiers);
        break;
      case SDLK_4:
        toggle(layers_.valid_frontiers);
        break;
      case SDLK_5:
        toggle(layers_.distance_wave);
        break;
      case SDLK_6:
        toggle(layers_.grid_path);
        break;
      case SDLK_7:
        toggle(layers_.path);
        break;
      case SDLK_8:
        toggle(layers_.beam);
        break;
      case SDLK_9:
        toggle(layers_.trail);
        break;
      default:
        break;
    }
  }

  void toggle(bool& layer) {
    layer = !layer;
    raster_dirty_ = dots_dirty_ = true;
  }

  // --- Simulation ----------------------------------------------------------------------

  // One tick: the operator's command (script first), the frontier check, the step.
  bool stepOnce() {
    if (sim_->status() != RunStatus::Running) return false;
    if (manual_) {
      if (player_) player_->applyDue(sim_->time(), input_);
      if (input_.finishRequested()) {
        sim_->finishManual();
      } else {
        const BodyTwist c = input_.command(o_.config.robot, o_.control);
        sim_->setManualCommand(c.u, c.omega);
        command_ = c;
      }
    }
    const bool running = sim_->step();
    ++ticks_since_compose_;
    const Pose2 p = sim_->pose();
    const Vec2& last = trail_.back();
    if (std::hypot(p.x - last.x, p.y - last.y) >= kTrailStep_m) trail_.push_back({p.x, p.y});
    if (!running) onRunEnded();
    return running;
  }

  bool pastExitTime() const { return batch_ && sim_->time() + 1e-9 >= o_.exit_after_s; }

  void advance(double wall_dt, Clock::time_point t_frame) {
    if (sim_->status() != RunStatus::Running) return;
    const double budget = unattended_ ? kUnattendedSimBudget_s : kInteractiveSimBudget_s;
    const auto within = [&] { return secondsBetween(t_frame, Clock::now()) < budget; };
    const double sim_before = sim_->time();
    if (step_ticks_ > 0) {
      for (; step_ticks_ > 0 && stepOnce(); --step_ticks_) {
      }
      step_ticks_ = 0;
      pacer_.reset();
    } else if (paused_) {
      was_paused_ = true;
    } else {
      // The first frame after a pause owes nothing for the time spent paused.
      const bool resumed = was_paused_;
      was_paused_ = false;
      if (max_speed_) {
        while (!pastExitTime() && stepOnce() && within()) {
        }
      } else {
        const std::int64_t due = pacer_.ticksDue(resumed ? 0.0 : wall_dt, speed_);
        std::int64_t ran = 0;
        while (ran < due && !pastExitTime() && within()) {
          ++ran;
          if (!stepOnce()) break;
        }
        pacer_.ran(ran, ran == due);
      }
    }
    // The achieved speed, smoothed over about half a second of frames.
    if (wall_dt > 0.0) {
      const double rate = (sim_->time() - sim_before) / wall_dt;
      sim_rate_ += (rate - sim_rate_) * std::min(1.0, wall_dt * 2.0);
    }
  }

  void onRunEnded() {
    RunResult result = sim_->result();
    result.has_seed = o_.has_seed;
    result.seed = o_.seed;
    final_metrics_ = result.metrics;
    if (sim_->noFrontierLeft()) {
      const Pose2 p = sim_->pose();
      std::fprintf(stderr,
                   "exsim view: no valid frontier is reachable from (%.3f, %.3f) at t = %.1f s: "
                   "the run ends\n",
                   p.x, p.y, sim_->time());
    }
    if (!o_.out_dir.empty()) {
      writeRunDirectory(o_.out_dir, result, o_.config);
      save_message_ = "saved to " + o_.out_dir;
    }
    std::cout << runResultJson(result, nullptr, 2) << std::endl;
    raster_dirty_ = true;
  }

  // --- Drawing -------------------------------------------------------------------------

  PixelRect mapViewport() const {
    int w = 0, h = 0;
    SDL_GetRendererOutputSize(sdl_.renderer(), &w, &h);
    return {0.0, 0.0, std::max(1.0, w - static_cast<double>(kPanelWidth_px)),
            static_cast<double>(h)};
  }

  void updateView() {
    const PixelRect vp = mapViewport();
    const GridGeometry& g = o_.world->truth.geometry();
    const ViewTransform fit = fitView(g, vp);
    min_ppm_ = fit.pixels_per_m / 4.0;
    max_ppm_ = 40.0 / g.resolution;  // 40 pixels per cell
    if (!view_initialised_) {
      view_ = fit;
      if (o_.focus && !focus_used_) {
        view_.center = {o_.focus->x, o_.focus->y};
        view_.pixels_per_m = std::min(vp.w, vp.h) / o_.focus->theta;
        focus_used_ = true;
      }
      view_initialised_ = true;
    }
    view_.viewport = vp;
    if (follow_) view_.center = {sim_->pose().x, sim_->pose().y};
  }

  // Live coverage: the simulation's own (the start's component, inside the area if any).
  void updateCoverage() {
    coverage_ = sim_->status() == RunStatus::Running ? sim_->coverage() : final_metrics_.coverage;
  }

  void render(bool screenshot) {
    const auto now = Clock::now();
    if (manual_) layers_.truth = false;
    updateView();
    updateCoverage();
    SDL_Renderer* r = sdl_.renderer();
    SDL_RenderSetViewport(r, nullptr);
    SDL_RenderSetClipRect(r, nullptr);
    SDL_SetRenderDrawColor(r, 60, 63, 70, 255);
    SDL_RenderClear(r);

    // The raster is recomposed when something changed, but not more often than 30 (big map:
    // 15) times a second, nor so often that composing takes over a quarter of the time.
    const double min_interval = unattended_ ? kComposeMinIntervalUnattended_s
                                : o_.world->truth.size() <= kSmallMapCells
                                    ? kComposeMinIntervalSmall_s
                                    : kComposeMinIntervalBig_s;
    const double since = secondsBetween(last_compose_, now);
    const bool changed = raster_dirty_ || ticks_since_compose_ > 0;
    const bool recompose = raster_.empty() || screenshot ||
                           (changed && since >= min_interval && since >= 4.0 * compose_s_);
    if (recompose) {
      const auto t0 = Clock::now();
      composeMapRaster(*sim_, layers_, raster_);
      compose_s_ = secondsBetween(t0, Clock::now());
      phase_s_[1] += compose_s_;
      ++composes_;
      ++raster_version_;
      last_compose_ = now;
      raster_dirty_ = false;
      ticks_since_compose_ = 0;
      dots_dirty_ = true;
    }
    if (dots_dirty_ || dots_cell_px_ != view_.pixels_per_m * o_.world->truth.geometry().resolution)
      collectValidFrontierDots();
    const PixelRect& vp = view_.viewport;
    const SDL_Rect clip{static_cast<int>(vp.x), static_cast<int>(vp.y), static_cast<int>(vp.w),
                        static_cast<int>(vp.h)};
    SDL_RenderSetClipRect(r, &clip);
    draw_.setView(view_);
    // The raster first, timed on its own, then the zoomed-out frontier dots over it, then
    // drawSimulation's vector layers (its raster call already done).
    auto t_phase = Clock::now();
    draw_.raster(o_.world->truth.geometry(), raster_, raster_version_);
    SDL_RenderFlush(r);
    phase_s_[2] += secondsBetween(t_phase, Clock::now());
    t_phase = Clock::now();
    if (!dots_.empty()) draw_.points(dots_, kValidFrontierDot, 2.0f);
    VectorsOnly vectors(draw_);
    drawSimulation(*sim_, layers_, vectors, raster_, false, raster_version_, trail_);
    SDL_RenderSetClipRect(r, nullptr);
    SDL_RenderFlush(r);
    phase_s_[3] += secondsBetween(t_phase, Clock::now());
    t_phase = Clock::now();

    ImGui_ImplSDLRenderer_NewFrame();
    ImGui_ImplSDL2_NewFrame();
    ImGui::NewFrame();
    drawPanel();
    ImGui::Render();
    ImGui_ImplSDLRenderer_RenderDrawData(ImGui::GetDrawData());
    SDL_RenderFlush(r);
    phase_s_[4] += secondsBetween(t_phase, Clock::now());
    if (screenshot && !o_.screenshot_path.empty()) writeScreenshot(o_.screenshot_path);
    t_phase = Clock::now();
    SDL_RenderPresent(r);
    phase_s_[5] += secondsBetween(t_phase, Clock::now());
  }

  // Zoomed out, a cell is less than a pixel and the raster drops most valid frontier cells:
  // they are drawn again as dots, one per pixel-sized group of cells.
  void collectValidFrontierDots() {
    const GridGeometry& g = o_.world->truth.geometry();
    dots_cell_px_ = view_.pixels_per_m * g.resolution;
    dots_dirty_ = false;
    dots_.clear();
    if (!layers_.valid_frontiers || dots_cell_px_ >= 1.5) return;
    const int k = std::max(1, static_cast<int>(1.0 / dots_cell_px_));
    const KnowledgeMap& km = sim_->knowledge();
    std::unordered_set<std::uint64_t> seen;
    // A copy: the rule drops the cells it rejects from the candidate list.
    const std::vector<std::uint32_t> candidates = km.candidateFrontierCells();
    for (const std::uint32_t f : candidates) {
      if (!km.isValidFrontier(f)) continue;
      const Cell c = g.cellAt(f);
      const std::uint64_t key =
          static_cast<std::uint64_t>(c.y / k) << 32 | static_cast<std::uint32_t>(c.x / k);
      if (seen.insert(key).second) dots_.push_back(g.cellCenter(c));
    }
  }

  void writeScreenshot(const std::string& path) {
    SDL_Renderer* r = sdl_.renderer();
    int w = 0, h = 0;
    SDL_GetRendererOutputSize(r, &w, &h);
    std::vector<unsigned char> rgb(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3);
    if (SDL_RenderReadPixels(r, nullptr, SDL_PIXELFORMAT_RGB24, rgb.data(), w * 3) != 0)
      throw InputError(std::string("cannot read the window's pixels: ") + SDL_GetError());
    RgbImage img(w, h);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        const std::size_t i = (static_cast<std::size_t>(y) * static_cast<std::size_t>(w) +
                               static_cast<std::size_t>(x)) *
                              3;
        img.at(x, y) = {rgb[i], rgb[i + 1], rgb[i + 2]};
      }
    }
    writePng(path, img);
    std::cerr << "exsim view: wrote " << path << " (" << w << "x" << h << ")\n";
  }

  void layerBox(const char* label, bool& layer) {
    if (ImGui::Checkbox(label, &layer)) raster_dirty_ = dots_dirty_ = true;
  }

  void drawPanel() {
    const ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos({io.DisplaySize.x - kPanelWidth_px, 0.0f});
    ImGui::SetNextWindowSize({kPanelWidth_px, io.DisplaySize.y});
    ImGui::Begin("exsim", nullptr,
                 ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                     ImGuiWindowFlags_NoSavedSettings);
    const GridGeometry& g = o_.world->truth.geometry();
    ImGui::Text("map %s (%d x %d, %.2f m)", o_.world->name.c_str(), g.width, g.height,
                g.resolution);
    ImGui::Text("strategy %s%s", o_.strategy.c_str(), manual_ ? " (you drive)" : "");

    ImGui::Separator();
    ImGui::TextDisabled("Run");
    if (ImGui::Button(paused_ ? "Play" : "Pause")) paused_ = !paused_;
    ImGui::SameLine();
    if (ImGui::Button("Step")) step_ticks_ = 1;
    ImGui::SameLine();
    if (ImGui::Button("+1 s"))
      step_ticks_ = static_cast<int>(std::lround(o_.config.scanner.beamRate()));
    ImGui::SameLine();
    ImGui::Checkbox("max", &max_speed_);
    ImGui::BeginDisabled(max_speed_);
    ImGui::SliderFloat("speed", &speed_, 1.0f, 1000.0f, "%.0fx", ImGuiSliderFlags_Logarithmic);
    ImGui::EndDisabled();
    ImGui::Text("%.1f fps, %.1fx real time", io.Framerate, sim_rate_);

    ImGui::Separator();
    ImGui::TextDisabled("Metrics");
    const RunMetrics& m = sim_->status() == RunStatus::Running ? sim_->metrics() : final_metrics_;
    const double area =
        static_cast<double>(sim_->knowledge().freeCount()) * g.resolution * g.resolution;
    ImGui::Text("status    %s%s", runStatusName(sim_->status()),
                sim_->noFrontierLeft() ? " (no valid frontier left)" : "");
    ImGui::Text("time      %.1f s", sim_->time());
    ImGui::Text("path      %.2f m", m.path_length_m);
    ImGui::Text("explored  %.1f m^2", area);
    ImGui::Text("coverage  %.1f %%", 100.0 * coverage_);
    ImGui::Text("reachable %.1f %% of %.0f m^2", 100.0 * sim_->coverageReachable(),
                m.reachable_area_m2);
    ImGui::Text("mode      %s%s", robotModeName(sim_->mode()),
                sim_->scanning() ? ", scanning" : "");
    ImGui::Text("replans %d  stops %d", m.replans, m.stops);
    ImGui::Text("fallbacks %d  contacts %d", m.fallbacks, m.contacts);
    ImGui::Text("guard holds %d (%.1f s)", m.holds, m.time_held_s);
    if (!save_message_.empty()) ImGui::TextWrapped("%s", save_message_.c_str());

    ImGui::Separator();
    ImGui::TextDisabled("Layers");
    ImGui::BeginDisabled(manual_);
    layerBox("1 ground truth", layers_.truth);
    ImGui::EndDisabled();
    layerBox("2 knowledge map", layers_.knowledge);
    layerBox("3 frontier cells", layers_.frontiers);
    layerBox("4 valid frontiers", layers_.valid_frontiers);
    layerBox("5 BFFPQ distance wave", layers_.distance_wave);
    layerBox("6 grid path", layers_.grid_path);
    layerBox("7 smoothed path", layers_.path);
    layerBox("8 beam", layers_.beam);
    layerBox("9 trail", layers_.trail);
    ImGui::Checkbox("c follow robot", &follow_);
    ImGui::SameLine();
    if (ImGui::Button("fit (Home)")) view_initialised_ = false;

    ImGui::Separator();
    ImGui::TextDisabled("Keys");
    if (manual_) {
      ImGui::TextWrapped(
          "Arrows/WASD drive, Space stops, F or Enter finishes. P pause, N step, M max "
          "speed, +/- speed.");
      ImGui::Text("command u %.2f m/s, w %.2f rad/s", command_.u, command_.omega);
    } else {
      ImGui::TextWrapped("Space/P pause, Right/N step, M max speed, +/- speed.");
    }
    ImGui::TextWrapped("Wheel zooms at the cursor, drag pans, Home fits, Esc/Q quits.");
    ImGui::End();
  }

  const ViewerOptions& o_;
  SdlSession sdl_;
  SdlDebugDraw draw_;
  SimPacer pacer_;
  std::unique_ptr<Simulation> sim_;
  bool manual_ = false;
  bool batch_ = false;
  bool unattended_ = false;
  OperatorInput input_;
  BodyTwist command_{};
  std::optional<InputScriptPlayer> player_;

  DrawLayers layers_;
  std::vector<DebugColor> raster_;
  std::uint64_t raster_version_ = 0;
  bool raster_dirty_ = true;
  std::int64_t ticks_since_compose_ = 0;
  Clock::time_point last_compose_{};
  double compose_s_ = 0.0;
  std::vector<Vec2> trail_;
  std::vector<Vec2> dots_;
  bool dots_dirty_ = true;
  double dots_cell_px_ = 0.0;

  ViewTransform view_;
  bool view_initialised_ = false;
  bool focus_used_ = false;
  bool follow_ = false;
  bool dragging_ = false;
  double min_ppm_ = 1e-3, max_ppm_ = 1e6;

  bool paused_ = false;
  bool was_paused_ = false;
  int step_ticks_ = 0;
  float speed_ = 1.0f;
  bool max_speed_ = false;
  bool quit_ = false;

  double coverage_ = 0.0;
  RunMetrics final_metrics_;
  std::string save_message_;
  std::int64_t frames_ = 0;
  double sim_rate_ = 0.0;
  // Wall time per phase: sim, compose, map raster, vector layers, panel, present.
  double phase_s_[6] = {};
  double work_s_ = 0.0;
  std::int64_t composes_ = 0;
};

}  // namespace

int runViewer(const ViewerOptions& options) {
  if (!options.world) throw InputError("exsim view: no map");
  ViewerApp app(options);
  return app.run();
}

}  // namespace exsim
