#pragma once

// The subject's window: full screen on a chosen QScreen, an OpenGL 4.5 core context of its
// own that the renderer draws in (the same shaders and pixels as headless EGL), and a
// Presenter whose flips are real swaps stamped on the session clock (experiments::SteadyClock).
//
// What it shows, by display kind: a 2D monitor's camera view, 1:1 at the display file's
// resolution and centred; a stereo monitor's composed image (anaglyph, side-by-side,
// top-bottom, row-interleaved), or each eye in its own back buffer for quad-buffered stereo;
// a light field either as the framelet stream (every framelet of a 3D frame in sequence, one
// per refresh, as the display's video input expects; with the display file's <outputs>, one
// full-screen window per output, each showing its framelets) or, in pilot mode, what a
// simulated eye at a chosen position would see (renderer/light_field_simulator.hpp).
//
// Timing: after each swap the window waits for the GPU (glFinish), then reads the clock; that
// is the flip's stamp. At open() it times 30 swaps: when they come far faster than the
// nominal refresh, the platform has no vertical-blank sync (Xvfb, some drivers), which the
// window reports, and exposures are then paced by the clock at the nominal rate.
//
// Input: key and mouse events go to the listener with their time on the session clock (the X
// server's stamp where it is on that clock, else the moment the window got the event).

#include "depthcue/experiments/display_presenter.hpp"
#include "depthcue/experiments/presenter.hpp"
#include "depthcue/protocols/display_description.hpp"
#include "depthcue/renderer/image.hpp"

#include <QImage>
#include <QWindow>
#include <functional>
#include <glm/vec3.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

class QOpenGLContext;

namespace depthcue::gui {

// A subject window could not be opened as asked (no stereo buffers, no GL 4.5 core, no such
// screen): the message says what the platform offered.
class GuiError : public Error {
public:
  using Error::Error;
};

enum class LightFieldView {
  Framelets, // the video signal, framelets in sequence
  Pilot,     // a simulated eye at pilotEyeMm (default: the display's design viewer)
};

struct SubjectWindowOptions {
  QScreen* screen = nullptr; // nullptr: the primary screen
  bool fullScreen = true;    // false: a window of the image's size (tests, pilots)
  LightFieldView lightField = LightFieldView::Framelets;
  std::optional<glm::dvec3> pilotEyeMm;
  // Keep a read-back of every frame the window draws (tests compare it with headless renders).
  bool captureFrames = false;
};

// What open() measured about presentation.
struct PresentationTiming {
  double nominalRefreshHz = 0.0; // the display file's (the light field: framelet rate)
  double screenRefreshHz = 0.0;  // what the screen reports
  std::optional<double> measuredRefreshHz;
  bool vsync = false;       // swaps wait for the vertical blank
  std::string vblankTiming; // for the sidecar
  std::vector<std::string> warnings;
};

// Key and mouse input, with times on the session clock.
struct InputListener {
  std::function<void(const std::string& keyName, int qtKey, bool autoRepeat, double timeS)>
      keyPressed;
  std::function<void(const std::string& keyName, bool autoRepeat, double timeS)> keyReleased;
  std::function<void(double dxPx, double dyPx, double timeS)> dragged; // left button held
  std::function<void(double steps)> wheel;
  // The window was asked to close; true lets it close now, false keeps it until its owner
  // closes it again (the session aborts first).
  std::function<bool()> closeRequested;
};

// Draws CPU images 1:1 and centred into a window's back buffer: one texture, re-allocated only
// when the image size changes, blitted through a read framebuffer. Needs the window's context
// current.
struct ImageBlitter {
  unsigned texture = 0;
  unsigned framebuffer = 0;
  int width = 0;
  int height = 0;
  void draw(const renderer::Image8& image, unsigned defaultFramebuffer, QSize framebufferSize,
            unsigned buffer);
  // The window's `buffer` as an image, row 0 at the top.
  static renderer::Image8 readBack(unsigned defaultFramebuffer, QSize framebufferSize,
                                   unsigned buffer);
  void release();
};

// A light field's second, third, ... video output: a full-screen window that shows the
// framelets the display file routes to it, swapping without waiting for its own vertical
// blank (the first output's paces them all). Outputs on one genlocked graphics card stay in
// step that way; across unsynchronised outputs a framelet may tear.
class OutputWindow final : public QWindow {
public:
  OutputWindow(QScreen* screen, bool fullScreen, QSize imageSize, bool captureFrames);
  ~OutputWindow() override;
  void showImage(const renderer::Image8& image);
  const renderer::Image8& lastCapture() const { return capture_; }

private:
  std::unique_ptr<QOpenGLContext> context_;
  ImageBlitter blitter_;
  bool captureFrames_ = false;
  renderer::Image8 capture_; // the last image drawn, when capturing
};

class SubjectWindow final : public QWindow, public experiments::Presenter {
  Q_OBJECT
public:
  SubjectWindow(const protocols::DisplayDescription& display, SubjectWindowOptions options);
  ~SubjectWindow() override;

  // Shows the window, creates its context and times the swaps. Throws GuiError.
  void open();
  const PresentationTiming& timing() const { return timing_; }
  std::string glVendor() const { return glVendor_; }
  std::string glRenderer() const { return glRenderer_; }
  std::string glVersion() const { return glVersion_; }
  std::string screenDescription() const;
  // What the subject sees, for the sidecar: "2D monitor", "light field pilot view: ...".
  std::string viewDescription() const;

  void setListener(InputListener listener) { listener_ = std::move(listener); }
  // Called after each stamped flip (before queued input is delivered), with the flip's time.
  void setFlipHook(std::function<void(double)> hook) { flipHook_ = std::move(hook); }

  // experiments::Presenter
  void setTrial(const experiments::PreparedTrial& trial) override;
  experiments::Flip present(double exposureTimeS) override;
  bool measuresFlips() const override { return true; }

  // The mouse rotation of 2D and stereo scenes, for the frames that follow.
  void setOrbit(const renderer::OrbitRotation& orbit);
  // Draws the held stimulus anew at its exposure time (after setOrbit) and shows it.
  void rerender(const std::string& overlay = {});
  // Shows the last presented stimulus again (after a rotation, or with `overlay` text along
  // the bottom, e.g. the number being typed); black when none.
  void showHeld(const std::string& overlay = {});
  void showBlack();
  // A text screen: `text` large and centred, `hint` smaller below (e.g. "Space: continue").
  void showText(const std::string& text, const std::string& hint);

  // The image the window drew last (before the swap), row 0 at the top, the window's size;
  // empty unless captureFrames.
  const renderer::Image8& lastCapture() const { return capture_; }
  // The same for light field output `output` (0: this window); outputs() counts them.
  const renderer::Image8& outputCapture(std::size_t output) const;
  std::size_t outputs() const { return outputs_.size() + 1; }
  // The size of the area images are drawn in, in device pixels.
  QSize framebufferSize() const;

protected:
  void keyPressEvent(QKeyEvent* event) override;
  void keyReleaseEvent(QKeyEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  bool event(QEvent* event) override;

private:
  void makeCurrent();
  void openOutputs(QSize imageSize);
  // Draws `image` (RGBA, row 0 at the top) centred and 1:1 into the back buffer `buffer`
  // (GL_BACK, GL_BACK_LEFT or GL_BACK_RIGHT), black around it.
  void drawImage(const renderer::Image8& image, unsigned buffer);
  double swapAndStamp();
  void waitUntil(double timeS) const;
  double eventTimeS(unsigned long long eventTimestampMs) const;
  std::vector<renderer::Image8> imagesOf(const experiments::PresentedFrame& frame) const;

  const protocols::DisplayDescription& display_;
  SubjectWindowOptions options_;
  // Which framelets each output shows at the refreshes of one 3D frame (a light field's
  // routedOutputs(), made once: they are fixed with the display); empty for other displays.
  const std::vector<protocols::LightFieldOutput> routes_;
  std::unique_ptr<QOpenGLContext> context_;
  std::unique_ptr<experiments::DisplayPresenter> presenter_;
  experiments::SteadyClock clock_;
  PresentationTiming timing_;
  std::string glVendor_, glRenderer_, glVersion_;
  InputListener listener_;
  std::function<void(double)> flipHook_;
  std::optional<double> exposureStartS_;
  std::vector<renderer::Image8> held_; // the last stimulus: one image, or left and right
  renderer::Image8 capture_;
  ImageBlitter blitter_;
  std::vector<std::unique_ptr<OutputWindow>> outputs_;
  bool dragging_ = false;
  QPointF lastDragPos_;
  double currentTimeS_ = 0.0; // the exposure time of the held stimulus
  bool closing_ = false;      // a close came while a session held the window
};

// Screens the platform has, for `depthcue screens`: one line each.
std::vector<std::string> describeScreens();
// The screen `nameOrIndex` names (its QScreen name, or its index in describeScreens()'s
// order); GuiError listing the screens otherwise.
QScreen* findScreen(const std::string& nameOrIndex);
// Warnings when the display file's resolution or size disagrees with `screen`.
std::vector<std::string> screenMismatches(const protocols::DisplayDescription& display,
                                          const QScreen& screen);

} // namespace depthcue::gui
