#include "python/render.h"

#include "python/errors.h"
#include "python/image.h"
#include "python/scene.h"

#include "look/look_name_check.h"
#include "render/render_scene.h"
#include "render/renderer.h"

#include <pybind11/stl.h>

#include <tbb/global_control.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

namespace py = pybind11;

namespace limner::python {

namespace {

struct RenderRequest {
  std::vector<int> frames;
  std::vector<std::string> aovs;  // {"all"}: every AOV the scene has
  int threads = 0;
  std::string look;
  PreparationCache* cache = nullptr;  // the Scene's
};

// What the worker thread and the waiting caller share.
struct RenderJob {
  std::mutex mutex;
  std::condition_variable changed;
  bool done = false;                   // under mutex
  std::atomic<int64_t> pixels{0};      // finished, over all frames
  std::atomic<bool> cancelled{false};
  std::atomic<int64_t> total_pixels{1};  // set once the first frame's size is known
  std::exception_ptr failure;          // the worker's, rethrown by the caller
  std::vector<Image> images;

  void finish() {
    {
      const std::lock_guard<std::mutex> lock(mutex);
      done = true;
    }
    changed.notify_all();
  }
};

// The worker: each frame loaded, built and rendered as run_render does (app/render_command.cpp).
void render_frames_of(const Shot& shot, const RenderRequest& request, RenderJob& job) {
  std::unique_ptr<tbb::global_control> thread_limit;
  if (request.threads > 0)
    thread_limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, request.threads);
  RenderSceneOptions scene_options;
  scene_options.look_override = request.look;
  scene_options.cache = request.cache;
  std::vector<std::string> aovs = request.aovs;
  for (size_t position = 0; position < request.frames.size() && !job.cancelled; ++position) {
    const int frame = request.frames[position];
    const SceneDesc scene = shot.load_frame(frame);
    request.cache->begin_render();
    const RenderScene render_scene(scene, scene_options);
    if (position == 0) {
      job.total_pixels = std::max<int64_t>(1, int64_t(scene.render.width) * scene.render.height * int64_t(request.frames.size()));
      if (aovs.size() == 1 && aovs.front() == "all") aovs = available_aov_names(render_scene);
      std::string listed;
      for (const std::string& aov : aovs) listed += (listed.empty() ? "" : ",") + aov;
      check_aov_names(render_scene, aovs, SourceLocation{"aovs=" + listed});
    }
    RenderOptions options;
    options.threads = request.threads;
    options.frame = shot.animation().sample_frame(frame);
    options.aovs = aovs;
    options.on_progress = [&job](int64_t pixels) {
      job.pixels += pixels;
      job.changed.notify_all();
    };
    options.cancelled = [&job] { return job.cancelled.load(); };
    std::pair<std::unique_ptr<ShotFrame>, std::unique_ptr<ShotFrame>> neighbours;  // for `motion`
    if (std::find(aovs.begin(), aovs.end(), "motion") != aovs.end())
      neighbours = shot.neighbour_frames(frame, scene_options, options);
    Image image;
    image.buffer = render_image(render_scene, options);
    image.aovs = aovs;
    image.frame = frame;
    image.write_options = frame_write_options(scene, frame);
    job.images.push_back(std::move(image));
  }
}

std::vector<Image> render(const Scene& scene, RenderRequest request, const py::object& progress) {
  check_look_name(request.look, SourceLocation{"look=" + request.look});
  if (request.threads < 0 || request.threads > kMaxRenderThreads)
    throw_input_error(SourceLocation{"threads=" + std::to_string(request.threads)},
                      "threads must be 0 (all cores) to " + std::to_string(kMaxRenderThreads));
  Shot shot = scene.shot();
  request.cache = &scene.cache();
  if (request.frames.empty()) request.frames.push_back(shot.animation().first_frame);

  auto job = std::make_shared<RenderJob>();
  std::exception_ptr stopped_by;  // the callback's exception, or a KeyboardInterrupt
  bool stopped_by_callback = false;
  {
    py::gil_scoped_release unlocked;
    shot.fit_camera_over(request.frames);
    std::thread worker([&shot, &request, job] {
      try {
        render_frames_of(shot, request, *job);
      } catch (const RenderCancelled&) {
      } catch (...) {
        job->failure = std::current_exception();
      }
      job->finish();
    });
    int64_t reported = -1;
    std::unique_lock<std::mutex> lock(job->mutex);
    while (!job->done) {
      // Woken by each finished tile when there is a callback to tell, at least every 0.1 s for Ctrl-C.
      job->changed.wait_for(lock, std::chrono::milliseconds(100), [&] {
        return job->done || (!job->cancelled && !progress.is_none() && job->pixels.load() != reported);
      });
      if (job->done || job->cancelled) continue;
      lock.unlock();
      {
        py::gil_scoped_acquire locked;
        try {
          if (PyErr_CheckSignals() != 0) throw py::error_already_set();
          if (!progress.is_none()) {
            reported = job->pixels.load();
            const py::object answer = progress(std::min(1.0, double(reported) / double(job->total_pixels.load())));
            if (!answer.is_none() && !answer.cast<bool>()) {
              stopped_by_callback = true;
              job->cancelled = true;
            }
          }
        } catch (...) {
          stopped_by = std::current_exception();
          job->cancelled = true;
        }
      }
      lock.lock();
    }
    lock.unlock();
    worker.join();
  }
  if (stopped_by) std::rethrow_exception(stopped_by);
  if (job->failure) std::rethrow_exception(job->failure);
  if (stopped_by_callback)
    throw_cancelled("the progress callback stopped the render after " + std::to_string(job->images.size()) + " of " +
                    std::to_string(request.frames.size()) + (request.frames.size() == 1 ? " frame" : " frames"));
  if (!progress.is_none()) progress(1.0);
  return std::move(job->images);
}

RenderRequest request_of(std::vector<std::string> aovs, int threads, std::string look) {
  RenderRequest request;
  request.aovs = std::move(aovs);
  request.threads = threads;
  request.look = std::move(look);
  return request;
}

}  // namespace

void bind_render(py::module_& module) {
  py::class_<Scene> scene = py::reinterpret_borrow<py::class_<Scene>>(module.attr("Scene"));
  scene.def(
      "render",
      [](const Scene& scene, std::optional<int> frame, std::vector<std::string> aovs, int threads, std::string look,
         const py::object& progress) {
        RenderRequest request = request_of(std::move(aovs), threads, std::move(look));
        if (frame) request.frames.push_back(*frame);
        return std::move(render(scene, std::move(request), progress).front());
      },
      py::arg("frame") = py::none(), py::kw_only(), py::arg("aovs") = std::vector<std::string>{},
      py::arg("threads") = 0, py::arg("look") = "", py::arg("progress") = py::none(),
      R"(Renders one frame (default: the animation's first) as `limner render` does and returns a limner.Image.
aovs: names (N, P, Z, uv, objectid, a look's such as layer0.thickness) or ["all"];
threads: 0 = all cores (the image is the same for any count); look: render every object with it (--look);
progress: called with the fraction done (0…1) on this thread; returning False stops the render (limner.Cancelled),
and an exception it raises stops it and is raised here. The GIL is released while rendering.)")
      .def(
          "render_frames",
          [](const Scene& scene, std::optional<std::vector<int>> frames, std::vector<std::string> aovs, int threads,
             std::string look, const py::object& progress) {
            RenderRequest request = request_of(std::move(aovs), threads, std::move(look));
            request.frames = frames ? *frames : scene.shot().animation_frames();
            if (request.frames.empty())
              throw_input_error(SourceLocation{"frames=[]"}, "no frames to render");
            return render(scene, std::move(request), progress);
          },
          py::arg("frames") = py::none(), py::kw_only(), py::arg("aovs") = std::vector<std::string>{},
          py::arg("threads") = 0, py::arg("look") = "", py::arg("progress") = py::none(),
          "Renders FRAMES (an iterable of frame numbers; default: every frame of the animation) and returns a list "
          "of limner.Image, one per frame. The automatic camera is fitted over them all, as for `limner render "
          "--frames`. Options as for render(); progress is the fraction of all frames.");
}

}  // namespace limner::python
