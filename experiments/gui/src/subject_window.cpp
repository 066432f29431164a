#include "depthcue/gui/subject_window.hpp"

#include "depthcue/experiments/trial_plan.hpp"
#include "depthcue/gui/key_mapping.hpp"
#include "depthcue/renderer/gl.hpp"
#include "depthcue/renderer/light_field_simulator.hpp"

#include <QGuiApplication>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QPainter>
#include <QScreen>
#include <QWheelEvent>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <thread>

namespace depthcue::gui {

namespace {

double nominalRefreshHz(const protocols::DisplayDescription& display, LightFieldView view) {
  if (const auto* lf = display.lightField()) {
    // The framelet stream flips once per framelet; the pilot view once per 3D frame.
    return view == LightFieldView::Framelets ? lf->framelets.refreshHz
                                             : experiments::displayFrameRateHz(display);
  }
  return experiments::displayFrameRateHz(display);
}

bool quadBuffered(const protocols::DisplayDescription& display) {
  const auto* stereo = display.stereoMonitor();
  return stereo != nullptr && stereo->output == protocols::StereoOutput::QuadBuffered;
}

QImage qimageOf(const renderer::Image8& image) {
  return QImage(image.pixels.data(), image.width, image.height, image.width * 4,
                QImage::Format_RGBA8888);
}

renderer::Image8 image8Of(const QImage& source) {
  const QImage image = source.convertToFormat(QImage::Format_RGBA8888);
  renderer::Image8 out(image.width(), image.height(), 4);
  for (int y = 0; y < image.height(); ++y) {
    std::copy_n(image.constScanLine(y), static_cast<std::size_t>(image.width()) * 4,
                &out.at(0, y, 0));
  }
  return out;
}

QFont screenFont(int pixelSize) {
  QFont font("DejaVu Sans");
  font.setPixelSize(std::max(pixelSize, 8));
  return font;
}

// Full screen on the window's screen, or a window of the image's size.
void showOnScreen(QWindow& window, bool fullScreen, QSize imageSize) {
  if (fullScreen) {
    // The screen's whole geometry first: without a window manager (a bare X server, a lab
    // machine's kiosk session) nobody else resizes a full-screen window.
    if (window.screen() != nullptr) {
      window.setGeometry(window.screen()->geometry());
    }
    window.showFullScreen();
  } else {
    window.resize(imageSize / window.devicePixelRatio());
    window.show();
  }
}

} // namespace

SubjectWindow::SubjectWindow(const protocols::DisplayDescription& display,
                             SubjectWindowOptions options)
    : display_(display), options_(std::move(options)),
      routes_(display.lightField() != nullptr ? display.lightField()->routedOutputs()
                                              : std::vector<protocols::LightFieldOutput>{}) {
  setSurfaceType(QSurface::OpenGLSurface);
  QSurfaceFormat format;
  format.setVersion(4, 5);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setDepthBufferSize(24);
  format.setSwapBehavior(QSurfaceFormat::DoubleBuffer);
  format.setSwapInterval(1);
  format.setStereo(quadBuffered(display));
  setFormat(format);
  if (options_.screen != nullptr) {
    setScreen(options_.screen);
  }
  setTitle("depthcue subject");
  setCursor(Qt::BlankCursor);
}

SubjectWindow::~SubjectWindow() {
  // GL objects go with the context; a window already destroyed by the platform cannot be made
  // current, and then the context's destruction frees them.
  outputs_.clear();
  if (context_ && context_->makeCurrent(this)) {
    presenter_.reset();
    blitter_.release();
    context_->doneCurrent();
  }
  presenter_.reset();
}

QSize SubjectWindow::framebufferSize() const {
  return size() * devicePixelRatio();
}

std::string SubjectWindow::viewDescription() const {
  if (const auto* lf = display_.lightField()) {
    if (options_.lightField == LightFieldView::Pilot) {
      const glm::dvec3 eye =
          options_.pilotEyeMm.value_or(glm::dvec3(0.0, lf->viewer.yMm, lf->viewer.zMm));
      return fmt::format("light field pilot view: a simulated eye at ({:g}, {:g}, {:g}) mm, not "
                         "the display",
                         eye.x, eye.y, eye.z);
    }
    return fmt::format("light field framelet stream on {} output(s)", outputs());
  }
  if (const auto* stereo = display_.stereoMonitor()) {
    return fmt::format("stereo monitor, {}", protocols::stereoOutputName(stereo->output));
  }
  return "2D monitor";
}

std::string SubjectWindow::screenDescription() const {
  const QScreen* s = screen();
  if (s == nullptr) {
    return "";
  }
  const QRect g = s->geometry();
  return fmt::format("{} ({}x{} at {},{}, {:.4g} Hz)", s->name().toStdString(), g.width(),
                     g.height(), g.x(), g.y(), s->refreshRate());
}

std::vector<renderer::Image8>
SubjectWindow::imagesOf(const experiments::PresentedFrame& frame) const {
  if (frame.monitor) {
    return {*frame.monitor};
  }
  if (frame.stereo) {
    if (quadBuffered(display_)) {
      return {frame.stereo->left, frame.stereo->right};
    }
    return {frame.stereo->composed};
  }
  if (frame.lightField) {
    if (options_.lightField == LightFieldView::Framelets) {
      return frame.lightField->framelets;
    }
    const auto& lf = *display_.lightField();
    const glm::dvec3 eye =
        options_.pilotEyeMm.value_or(glm::dvec3(0.0, lf.viewer.yMm, lf.viewer.zMm));
    return {renderer::toImage8(renderer::simulateLightFieldView(lf, frame.lightField->views, eye))};
  }
  return {};
}

void SubjectWindow::open() {
  QSize imageSize;
  if (const auto* lf = display_.lightField()) {
    imageSize = options_.lightField == LightFieldView::Framelets
                    ? QSize(lf->framelets.widthPx, lf->framelets.heightPx)
                    : QSize(0, 0);
    if (options_.lightField == LightFieldView::Pilot) {
      const renderer::SimulatorOptions sim;
      imageSize = QSize(sim.widthPx, sim.heightPx);
    }
  } else {
    const auto* monitor =
        display_.monitor2d() != nullptr ? display_.monitor2d() : &display_.stereoMonitor()->monitor;
    imageSize = QSize(monitor->widthPx, monitor->heightPx);
  }
  showOnScreen(*this, options_.fullScreen, imageSize);
  context_ = std::make_unique<QOpenGLContext>();
  context_->setFormat(format());
  if (!context_->create()) {
    throw GuiError("the subject window: no OpenGL context could be created");
  }
  const QSurfaceFormat got = context_->format();
  if (got.majorVersion() < 4 || (got.majorVersion() == 4 && got.minorVersion() < 5) ||
      got.profile() != QSurfaceFormat::CoreProfile) {
    throw GuiError(fmt::format("the subject window needs OpenGL 4.5 core; the platform gave "
                               "{}.{} ({})",
                               got.majorVersion(), got.minorVersion(),
                               got.profile() == QSurfaceFormat::CoreProfile ? "core" : "not core"));
  }
  if (quadBuffered(display_) && !got.stereo()) {
    throw GuiError("quad-buffered stereo: this screen's OpenGL surface offers no stereo "
                   "(left/right) back buffers; use another output (anaglyph-red-cyan, "
                   "side-by-side, top-bottom, row-interleaved) or a driver with stereo visuals");
  }
  // The window must be exposed, at its final size, before its first swap counts (full screen
  // arrives from the window system after show()).
  const QSize wanted =
      options_.fullScreen && screen() != nullptr ? screen()->geometry().size() : size();
  for (int i = 0; i < 300 && (!isExposed() || size() != wanted); ++i) {
    QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
  }
  // The subject's keys must reach this window, whatever had the keyboard before.
  requestActivate();
  for (int i = 0; i < 100 && !isActive(); ++i) {
    QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
  }
  makeCurrent();
  glVendor_ = reinterpret_cast<const char*>(glGetString(GL_VENDOR));
  glRenderer_ = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  glVersion_ = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  presenter_ = std::make_unique<experiments::DisplayPresenter>(display_);
  openOutputs(imageSize);

  // Time 30 swaps of a black frame: with vertical-blank sync each waits for a refresh.
  timing_.nominalRefreshHz = nominalRefreshHz(display_, options_.lightField);
  timing_.screenRefreshHz = screen() != nullptr ? screen()->refreshRate() : 0.0;
  const renderer::Image8 black;
  std::vector<double> stamps;
  for (int i = 0; i < 31; ++i) {
    drawImage(black, GL_BACK);
    stamps.push_back(swapAndStamp());
  }
  std::vector<double> intervals;
  for (std::size_t i = 1; i < stamps.size(); ++i) {
    intervals.push_back(stamps[i] - stamps[i - 1]);
  }
  std::sort(intervals.begin(), intervals.end());
  const double medianS = intervals[intervals.size() / 2];
  const double iqrS = intervals[intervals.size() * 3 / 4] - intervals[intervals.size() / 4];
  const double nominalPeriodS = 1.0 / timing_.nominalRefreshHz;
  // Swaps that wait for the vertical blank come once per refresh, tightly: the median within
  // 10 % of a refresh period (the display file's, or the rate the screen reports) and the
  // interquartile range under 10 % of it. A slow swap without sync (software GL under load) is
  // neither that regular nor, but by chance, that close to a period.
  const auto nearPeriod = [&](double hz) { return hz > 0.0 && std::abs(medianS * hz - 1.0) < 0.1; };
  timing_.vsync = (nearPeriod(timing_.nominalRefreshHz) || nearPeriod(timing_.screenRefreshHz)) &&
                  iqrS < 0.1 * medianS;
  if (timing_.vsync) {
    timing_.measuredRefreshHz = 1.0 / medianS;
    timing_.vblankTiming = "swap-synchronised (swaps come once per refresh): each flip stamped "
                           "after the swap completed "
                           "(glFinish); no hardware vertical-blank timestamps";
    const double offBy =
        std::abs(*timing_.measuredRefreshHz - timing_.nominalRefreshHz) / timing_.nominalRefreshHz;
    if (offBy > 0.01) {
      timing_.warnings.push_back(fmt::format(
          "measured refresh {:.3f} Hz differs from the display file's {:.3f} Hz by {:.1f} %",
          *timing_.measuredRefreshHz, timing_.nominalRefreshHz, offBy * 100.0));
    }
  } else {
    timing_.vblankTiming = fmt::format(
        "unavailable: swaps return at once, not once per refresh (median {:.3f} ms, "
        "interquartile range {:.3f} ms, nominal period {:.3f} ms), so this platform gives no "
        "vertical-blank sync or timing (Xvfb, some drivers); frames are paced by the clock at "
        "the nominal rate and flip stamps are the swaps' return times",
        medianS * 1000.0, iqrS * 1000.0, nominalPeriodS * 1000.0);
    timing_.warnings.push_back("no vertical-blank timing on this screen: exposure durations and "
                               "flip stamps are approximate");
  }
  if (screen() != nullptr) {
    for (std::string& w : screenMismatches(display_, *screen())) {
      timing_.warnings.push_back(std::move(w));
    }
  }
}

void SubjectWindow::openOutputs(QSize imageSize) {
  const auto* lf = display_.lightField();
  if (lf == nullptr || options_.lightField != LightFieldView::Framelets || lf->outputs.size() < 2) {
    return;
  }
  // Output 0 is this window; each further one opens on the screen the display file names, or
  // on the screens after this one in the window system's order.
  const QList<QScreen*> screens = QGuiApplication::screens();
  const qsizetype first = std::max<qsizetype>(screens.indexOf(screen()), 0);
  for (std::size_t k = 1; k < lf->outputs.size(); ++k) {
    QScreen* target = nullptr;
    if (!lf->outputs[k].screen.empty()) {
      target = findScreen(lf->outputs[k].screen);
    } else if (first + static_cast<qsizetype>(k) < screens.size()) {
      target = screens[first + static_cast<qsizetype>(k)];
    } else {
      target = screen();
      timing_.warnings.push_back(fmt::format(
          "light field output {} has no screen of its own: it opens on {} (name one in the "
          "display file's <output screen=..>)",
          k, screenDescription()));
    }
    outputs_.push_back(std::make_unique<OutputWindow>(target, options_.fullScreen, imageSize,
                                                      options_.captureFrames));
  }
  // The subject's keys go to the first output.
  requestActivate();
}

const renderer::Image8& SubjectWindow::outputCapture(std::size_t output) const {
  return output == 0 ? capture_ : outputs_.at(output - 1)->lastCapture();
}

void SubjectWindow::makeCurrent() {
  if (!context_->makeCurrent(this)) {
    throw GuiError("the subject window's OpenGL context could not be made current");
  }
}

void ImageBlitter::draw(const renderer::Image8& image, unsigned defaultFramebuffer, QSize fb,
                        unsigned buffer) {
  if (texture == 0) {
    glGenTextures(1, &texture);
    glGenFramebuffers(1, &framebuffer);
  }
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, defaultFramebuffer);
  glDrawBuffer(buffer);
  glViewport(0, 0, fb.width(), fb.height());
  glDisable(GL_SCISSOR_TEST);
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  if (image.width == 0) {
    return;
  }
  glBindTexture(GL_TEXTURE_2D, texture);
  if (image.width != width || image.height != height) {
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, image.width, image.height, 0, GL_RGBA,
                 GL_UNSIGNED_BYTE, nullptr);
    width = image.width;
    height = image.height;
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer);
    glFramebufferTexture2D(GL_READ_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture, 0);
  }
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, image.width, image.height, GL_RGBA, GL_UNSIGNED_BYTE,
                  image.pixels.data());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer);
  // Centred 1:1; texture row 0 is the image's top, so the blit flips it upright.
  const int x0 = (fb.width() - image.width) / 2;
  const int y0 = (fb.height() - image.height) / 2;
  glBlitFramebuffer(0, 0, image.width, image.height, x0, y0 + image.height, x0 + image.width, y0,
                    GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

renderer::Image8 ImageBlitter::readBack(unsigned defaultFramebuffer, QSize fb, unsigned buffer) {
  renderer::Image8 out(fb.width(), fb.height(), 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, defaultFramebuffer);
  glReadBuffer(buffer);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  std::vector<std::uint8_t> rows(out.pixels.size());
  glReadPixels(0, 0, fb.width(), fb.height(), GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
  const std::size_t stride = static_cast<std::size_t>(fb.width()) * 4;
  for (int y = 0; y < fb.height(); ++y) {
    std::copy_n(&rows[static_cast<std::size_t>(fb.height() - 1 - y) * stride], stride,
                &out.at(0, y, 0));
  }
  return out;
}

void ImageBlitter::release() {
  if (texture != 0) {
    glDeleteTextures(1, &texture);
    glDeleteFramebuffers(1, &framebuffer);
    texture = framebuffer = 0;
  }
}

void SubjectWindow::drawImage(const renderer::Image8& image, unsigned buffer) {
  const QSize fb = framebufferSize();
  blitter_.draw(image, context_->defaultFramebufferObject(), fb, buffer);
  if (options_.captureFrames && buffer != GL_BACK_RIGHT) {
    capture_ = ImageBlitter::readBack(context_->defaultFramebufferObject(), fb, buffer);
  }
}

// ---- a light field's further outputs ---------------------------------------------------------

OutputWindow::OutputWindow(QScreen* onScreen, bool fullScreen, QSize imageSize, bool captureFrames)
    : captureFrames_(captureFrames) {
  setSurfaceType(QSurface::OpenGLSurface);
  QSurfaceFormat format;
  format.setVersion(4, 5);
  format.setProfile(QSurfaceFormat::CoreProfile);
  // Only the first output waits for the vertical blank; these follow it without waiting, so
  // one thread can feed every output once per refresh.
  format.setSwapInterval(0);
  setFormat(format);
  if (onScreen != nullptr) {
    setScreen(onScreen);
  }
  setTitle("depthcue light field output");
  setCursor(Qt::BlankCursor);
  showOnScreen(*this, fullScreen, imageSize);
  context_ = std::make_unique<QOpenGLContext>();
  context_->setFormat(format);
  if (!context_->create()) {
    throw GuiError("a light field output window: no OpenGL context could be created");
  }
  const QSize wanted = fullScreen && screen() != nullptr ? screen()->geometry().size() : size();
  for (int i = 0; i < 300 && (!isExposed() || size() != wanted); ++i) {
    QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
  }
}

OutputWindow::~OutputWindow() {
  if (context_ && context_->makeCurrent(this)) {
    blitter_.release();
    context_->doneCurrent();
  }
}

void OutputWindow::showImage(const renderer::Image8& image) {
  if (!context_->makeCurrent(this)) {
    throw GuiError("a light field output window's OpenGL context could not be made current");
  }
  const QSize fb = size() * devicePixelRatio();
  blitter_.draw(image, context_->defaultFramebufferObject(), fb, GL_BACK);
  if (captureFrames_) {
    capture_ = ImageBlitter::readBack(context_->defaultFramebufferObject(), fb, GL_BACK);
  }
  context_->swapBuffers(this);
}

double SubjectWindow::swapAndStamp() {
  context_->swapBuffers(this);
  glFinish();
  const double stamp = clock_.nowS();
  if (flipHook_) {
    flipHook_(stamp);
  }
  // Input that came during the frame reaches the listener now, stamped by its own time.
  QCoreApplication::processEvents(QEventLoop::AllEvents);
  makeCurrent();
  return stamp;
}

void SubjectWindow::waitUntil(double timeS) const {
  // Sleep to within 2 ms, then spin: a sleep alone can overshoot by a scheduler tick.
  while (true) {
    const double left = timeS - clock_.nowS();
    if (left <= 0.0) {
      return;
    }
    if (left > 0.002) {
      std::this_thread::sleep_for(std::chrono::duration<double>(left - 0.002));
    }
  }
}

void SubjectWindow::setTrial(const experiments::PreparedTrial& trial) {
  makeCurrent();
  presenter_->setTrial(trial);
  const stimuli::Scene& scene = trial.scene;
  const bool black = scene.volumes.empty() && scene.polylines.empty() && scene.boxes.empty() &&
                     scene.rectangles.empty() && scene.markers.empty();
  if (!black) {
    exposureStartS_.reset(); // a new exposure; the black frame after one keeps its clock
  }
}

experiments::Flip SubjectWindow::present(double exposureTimeS) {
  if (closing_) {
    // Closing: the rest of the exposure is not shown (the session aborts without its answer).
    return experiments::Flip{clock_.nowS(), 0};
  }
  makeCurrent();
  const experiments::PresentedFrame frame = presenter_->render(exposureTimeS);
  std::vector<renderer::Image8> images = imagesOf(frame);
  const double periodS = 1.0 / timing_.nominalRefreshHz;
  double firstFlip = 0.0;
  const bool framelets = frame.lightField && options_.lightField == LightFieldView::Framelets;
  const std::size_t flips = framelets ? display_.lightField()->refreshesPerFrame() : 1;
  int droppedWithin = 0;
  std::optional<double> lastStamp;
  for (std::size_t i = 0; i < flips; ++i) {
    const auto frameletOf = [&](std::size_t output) -> const renderer::Image8& {
      const std::vector<int>& list = routes_[output].framelets;
      return images[static_cast<std::size_t>(list[std::min(i, list.size() - 1)])];
    };
    // This window's context is current here: made so above, kept by the swap, and made so
    // again after the other outputs have drawn.
    if (quadBuffered(display_)) {
      drawImage(images[1], GL_BACK_RIGHT);
      drawImage(images[0], GL_BACK_LEFT);
    } else if (framelets) {
      drawImage(frameletOf(0), GL_BACK);
    } else {
      drawImage(images.empty() ? renderer::Image8() : images[0], GL_BACK);
    }
    // Every flip waits for its due time: without vertical-blank sync the clock paces the
    // frames; with it, a frame due later than the next refresh (a 12.5 Hz light field pilot on
    // a 60 Hz screen, a 60 Hz protocol on a 144 Hz monitor) must not go out early, so the
    // swap is issued half a refresh before the due time and lands on the refresh nearest it.
    if (exposureStartS_) {
      const double dueS = *exposureStartS_ + exposureTimeS + static_cast<double>(i) * periodS;
      const double screenPeriodS =
          timing_.measuredRefreshHz ? 1.0 / *timing_.measuredRefreshHz : 0.0;
      waitUntil(dueS - (timing_.vsync ? 0.5 * screenPeriodS : 0.0));
    }
    if (framelets) {
      for (std::size_t k = 1; k < routes_.size(); ++k) {
        outputs_[k - 1]->showImage(frameletOf(k));
      }
      makeCurrent();
    }
    const double stamp = swapAndStamp();
    if (i == 0) {
      firstFlip = stamp;
    } else if (lastStamp && (stamp - *lastStamp) > 1.5 * periodS) {
      // A framelet that came late inside this frame: the refreshes it missed.
      droppedWithin += static_cast<int>(std::lround((stamp - *lastStamp) / periodS)) - 1;
    }
    lastStamp = stamp;
    if (!exposureStartS_) {
      // The exposure's clock starts at its first flip: later frames are due at whole periods
      // after it, however long the first frame took to draw.
      exposureStartS_ = stamp - exposureTimeS;
    }
    if (closing_) {
      break; // the window is being closed: the session aborts once this frame returns
    }
  }
  if (!framelets) {
    held_ = std::move(images);
  } else {
    held_.clear();
  }
  currentTimeS_ = exposureTimeS;
  return experiments::Flip{firstFlip, droppedWithin};
}

void SubjectWindow::setOrbit(const renderer::OrbitRotation& orbit) {
  makeCurrent();
  presenter_->setOrbit(orbit);
}

void SubjectWindow::rerender(const std::string& overlay) {
  makeCurrent();
  held_ = imagesOf(presenter_->render(currentTimeS_));
  showHeld(overlay);
}

void SubjectWindow::showHeld(const std::string& overlay) {
  makeCurrent();
  std::vector<renderer::Image8> images = held_;
  if (images.empty()) {
    const QSize fb = framebufferSize();
    images.emplace_back(fb.width(), fb.height(), 4);
    for (std::size_t i = 3; i < images[0].pixels.size(); i += 4) {
      images[0].pixels[i] = 255;
    }
  }
  if (!overlay.empty()) {
    for (renderer::Image8& image : images) {
      QImage canvas = qimageOf(image).copy();
      QPainter painter(&canvas);
      painter.setFont(screenFont(canvas.height() / 14));
      painter.setPen(Qt::white);
      painter.fillRect(QRect(0, canvas.height() * 5 / 6, canvas.width(), canvas.height() / 6),
                       QColor(0, 0, 0, 200));
      painter.drawText(QRect(0, canvas.height() * 5 / 6, canvas.width(), canvas.height() / 6),
                       Qt::AlignCenter, QString::fromStdString(overlay));
      painter.end();
      image = image8Of(canvas);
    }
  }
  if (quadBuffered(display_) && images.size() == 2) {
    drawImage(images[1], GL_BACK_RIGHT);
    drawImage(images[0], GL_BACK_LEFT);
  } else {
    drawImage(images[0], GL_BACK);
  }
  swapAndStamp();
}

void SubjectWindow::showBlack() {
  makeCurrent();
  held_.clear();
  drawImage(renderer::Image8(), GL_BACK);
  swapAndStamp();
}

void SubjectWindow::showText(const std::string& text, const std::string& hint) {
  makeCurrent();
  const QSize fb = framebufferSize();
  if (fb.isEmpty()) {
    return; // closed: nothing to draw on
  }
  QImage canvas(fb, QImage::Format_RGBA8888);
  canvas.fill(QColor(40, 40, 40));
  QPainter painter(&canvas);
  painter.setPen(QColor(235, 235, 235));
  // Large enough to read from the viewing distance: a line is a 16th of the screen height.
  painter.setFont(screenFont(fb.height() / 16));
  const QRect body(fb.width() / 10, fb.height() / 8, fb.width() * 8 / 10, fb.height() * 6 / 10);
  painter.drawText(body, Qt::AlignCenter | Qt::TextWordWrap, QString::fromStdString(text));
  painter.setFont(screenFont(fb.height() / 28));
  painter.setPen(QColor(170, 170, 170));
  painter.drawText(QRect(0, fb.height() * 8 / 10, fb.width(), fb.height() / 10), Qt::AlignCenter,
                   QString::fromStdString(hint));
  painter.end();
  const renderer::Image8 image = image8Of(canvas);
  if (quadBuffered(display_)) {
    drawImage(image, GL_BACK_RIGHT);
    drawImage(image, GL_BACK_LEFT);
  } else {
    drawImage(image, GL_BACK);
  }
  swapAndStamp();
}

double SubjectWindow::eventTimeS(unsigned long long eventTimestampMs) const {
  // X11 servers (Xorg, Xvfb) stamp input with CLOCK_MONOTONIC in milliseconds, 32 bits wide:
  // where the stamp is on our clock (at most 5 s ago), it is the better time; synthetic and
  // other platforms' events carry other stamps, and then the moment of arrival is used.
  const double nowS = clock_.nowS();
  const auto nowMs = static_cast<unsigned long long>(nowS * 1000.0) & 0xffffffffULL;
  const unsigned long long ageMs = (nowMs - (eventTimestampMs & 0xffffffffULL)) & 0xffffffffULL;
  return ageMs <= 5000 ? nowS - static_cast<double>(ageMs) / 1000.0 : nowS;
}

void SubjectWindow::keyPressEvent(QKeyEvent* event) {
  const double t = eventTimeS(event->timestamp());
  if (listener_.keyPressed) {
    listener_.keyPressed(keyNameOf(event->key()).value_or(""), event->key(), event->isAutoRepeat(),
                         t);
  }
}

void SubjectWindow::keyReleaseEvent(QKeyEvent* event) {
  const double t = eventTimeS(event->timestamp());
  if (listener_.keyReleased) {
    listener_.keyReleased(keyNameOf(event->key()).value_or(""), event->isAutoRepeat(), t);
  }
}

void SubjectWindow::mousePressEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton) {
    dragging_ = true;
    lastDragPos_ = event->position();
  }
}

void SubjectWindow::mouseMoveEvent(QMouseEvent* event) {
  if (!dragging_) {
    return;
  }
  const QPointF d = (event->position() - lastDragPos_) * devicePixelRatio();
  lastDragPos_ = event->position();
  if (listener_.dragged) {
    listener_.dragged(d.x(), d.y(), eventTimeS(event->timestamp()));
  }
}

void SubjectWindow::mouseReleaseEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton) {
    dragging_ = false;
  }
}

void SubjectWindow::wheelEvent(QWheelEvent* event) {
  if (listener_.wheel) {
    listener_.wheel(event->angleDelta().y() / 120.0);
  }
}

bool SubjectWindow::event(QEvent* event) {
  if (event->type() == QEvent::Close && listener_.closeRequested) {
    // A session is attached: it decides. Until it lets go, the window (and so its GL surface)
    // stays, so a frame in progress can finish and every recorded row be kept.
    if (!listener_.closeRequested()) {
      closing_ = true;
      event->ignore();
      return true;
    }
  }
  return QWindow::event(event);
}

std::vector<std::string> describeScreens() {
  std::vector<std::string> lines;
  const QList<QScreen*> screens = QGuiApplication::screens();
  for (int i = 0; i < screens.size(); ++i) {
    const QScreen* s = screens[i];
    const QRect g = s->geometry();
    const QSizeF mm = s->physicalSize();
    lines.push_back(fmt::format("{}  {}  {}x{} at {},{}  device pixel ratio {:.3g}  {:.4g} Hz  "
                                "{:.0f} x {:.0f} mm{}",
                                i, s->name().toStdString(), g.width(), g.height(), g.x(), g.y(),
                                s->devicePixelRatio(), s->refreshRate(), mm.width(), mm.height(),
                                s == QGuiApplication::primaryScreen() ? "  (primary)" : ""));
  }
  return lines;
}

QScreen* findScreen(const std::string& nameOrIndex) {
  const QList<QScreen*> screens = QGuiApplication::screens();
  for (QScreen* s : screens) {
    if (s->name().toStdString() == nameOrIndex) {
      return s;
    }
  }
  bool number = false;
  const int index = QString::fromStdString(nameOrIndex).toInt(&number);
  if (number && index >= 0 && index < screens.size()) {
    return screens[index];
  }
  std::string known;
  for (int i = 0; i < screens.size(); ++i) {
    known += fmt::format("{}{} ({})", i > 0 ? ", " : "", i, screens[i]->name().toStdString());
  }
  throw GuiError(fmt::format("--screen {}: no such screen (screens: {})", nameOrIndex, known));
}

std::vector<std::string> screenMismatches(const protocols::DisplayDescription& display,
                                          const QScreen& screen) {
  std::vector<std::string> out;
  const QSize px = screen.geometry().size() * screen.devicePixelRatio();
  const QSizeF mm = screen.physicalSize();
  int widthPx = 0;
  int heightPx = 0;
  double widthMm = 0.0;
  double heightMm = 0.0;
  if (const auto* lf = display.lightField()) {
    widthPx = lf->framelets.widthPx;
    heightPx = lf->framelets.heightPx;
  } else {
    const auto* m =
        display.monitor2d() != nullptr ? display.monitor2d() : &display.stereoMonitor()->monitor;
    widthPx = m->widthPx;
    heightPx = m->heightPx;
    widthMm = m->widthMm;
    heightMm = m->heightMm;
  }
  const std::string name = screen.name().toStdString();
  if (px.width() != widthPx || px.height() != heightPx) {
    out.push_back(fmt::format("display file '{}' is {}x{} px; screen '{}' is {}x{} px",
                              display.name(), widthPx, heightPx, name, px.width(), px.height()));
  }
  if (widthMm > 0.0 && mm.width() > 0.0 &&
      (std::abs(mm.width() - widthMm) > 0.02 * widthMm ||
       std::abs(mm.height() - heightMm) > 0.02 * heightMm)) {
    out.push_back(fmt::format("display file '{}' is {:.1f} x {:.1f} mm; screen '{}' reports "
                              "{:.0f} x {:.0f} mm (sizes in mm set the stimuli's geometry)",
                              display.name(), widthMm, heightMm, name, mm.width(), mm.height()));
  }
  return out;
}

} // namespace depthcue::gui
