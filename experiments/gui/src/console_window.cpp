#include "depthcue/gui/console_window.hpp"

#include "depthcue/analysis/psychometric.hpp"
#include "depthcue/core/error.hpp"
#include "depthcue/core/parse_number.hpp"
#include "depthcue/core/sha256.hpp"
#include "depthcue/experiments/adaptive_summary.hpp"
#include "depthcue/experiments/model_observer.hpp"
#include "depthcue/experiments/session.hpp"
#include "depthcue/experiments/session_setup.hpp"
#include "depthcue/experiments/trial_plan.hpp"
#include "depthcue/reports/one_way.hpp"
#include "depthcue/reports/psychometric_fits.hpp"
#include "depthcue/results/csv_reader.hpp"
#include "depthcue/results/pooling.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QGuiApplication>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPainter>
#include <QPainterPath>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QScreen>
#include <QSettings>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>
#include <algorithm>
#include <filesystem>
#include <fmt/format.h>
#include <regex>

namespace depthcue::gui {

namespace fs = std::filesystem;

// ---- the live plot of adaptive tracks: level over the track's trials --------------------------

class TrackPlot final : public QWidget {
public:
  explicit TrackPlot(QWidget* parent) : QWidget(parent) { setMinimumHeight(160); }
  void clear() {
    series_.clear();
    update();
  }
  void add(const std::string& track, double level) {
    series_[track].push_back(level);
    update();
  }
  bool empty() const { return series_.empty(); }
  std::map<std::string, std::size_t> counts() const {
    std::map<std::string, std::size_t> out;
    for (const auto& [name, levels] : series_) {
      out[name] = levels.size();
    }
    return out;
  }

protected:
  void paintEvent(QPaintEvent*) override {
    QPainter p(this);
    p.fillRect(rect(), Qt::white);
    p.setPen(Qt::gray);
    const QRectF area = QRectF(rect()).adjusted(40, 10, -10, -24);
    p.drawRect(area);
    if (series_.empty()) {
      p.drawText(area, Qt::AlignCenter, "adaptive tracks appear here (none in this protocol)");
      return;
    }
    double lo = 1e300;
    double hi = -1e300;
    std::size_t longest = 1;
    for (const auto& [name, levels] : series_) {
      lo = std::min(lo, *std::min_element(levels.begin(), levels.end()));
      hi = std::max(hi, *std::max_element(levels.begin(), levels.end()));
      longest = std::max(longest, levels.size());
    }
    if (hi - lo < 1e-9) {
      hi = lo + 1.0;
    }
    p.drawText(QRectF(0, area.top(), 38, 14), Qt::AlignRight, QString::number(hi, 'g', 4));
    p.drawText(QRectF(0, area.bottom() - 14, 38, 14), Qt::AlignRight, QString::number(lo, 'g', 4));
    p.drawText(QRectF(area.left(), area.bottom() + 4, area.width(), 16), Qt::AlignCenter,
               "trial of the track");
    const std::array<QColor, 4> colours = {QColor(31, 119, 180), QColor(214, 39, 40),
                                           QColor(44, 160, 44), QColor(148, 103, 189)};
    std::size_t k = 0;
    for (const auto& [name, levels] : series_) {
      QPainterPath path;
      for (std::size_t i = 0; i < levels.size(); ++i) {
        const QPointF at(area.left() + area.width() * (static_cast<double>(i) + 0.5) /
                                           static_cast<double>(longest),
                         area.bottom() - area.height() * (levels[i] - lo) / (hi - lo));
        i == 0 ? path.moveTo(at) : path.lineTo(at);
      }
      p.setPen(QPen(colours[k % colours.size()], 2));
      p.drawPath(path);
      p.drawText(QPointF(area.left() + 6, area.top() + 14 + 14 * static_cast<double>(k)),
                 QString::fromStdString(name));
      ++k;
    }
  }

private:
  std::map<std::string, std::vector<double>> series_;
};

// ---- the psychometric plot: observed proportions and the fitted curve -------------------------

class PsychometricPlot final : public QWidget {
public:
  explicit PsychometricPlot(QWidget* parent) : QWidget(parent) { setMinimumHeight(200); }
  struct Fit {
    analysis::PsychometricShape shape = analysis::PsychometricShape::Gauss;
    double mu = 0, sigma = 1, guess = 0.5, lapse = 0;
  };
  void set(std::vector<std::pair<double, double>> points, std::optional<Fit> fit) {
    points_ = std::move(points);
    fit_ = fit;
    update();
  }

protected:
  void paintEvent(QPaintEvent*) override {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(rect(), Qt::white);
    const QRectF area = QRectF(rect()).adjusted(44, 10, -10, -28);
    p.setPen(Qt::gray);
    p.drawRect(area);
    if (points_.empty()) {
      p.drawText(area, Qt::AlignCenter, "Analyze draws the psychometric fit here");
      return;
    }
    double lo = points_.front().first;
    double hi = lo;
    for (const auto& [x, y] : points_) {
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
    const double pad = std::max((hi - lo) * 0.1, 1e-6);
    lo -= pad;
    hi += pad;
    const auto map = [&](double x, double y) {
      return QPointF(area.left() + area.width() * (x - lo) / (hi - lo),
                     area.bottom() - area.height() * y);
    };
    p.drawText(QRectF(0, area.top(), 40, 14), Qt::AlignRight, "1.0");
    p.drawText(QRectF(0, area.bottom() - 14, 40, 14), Qt::AlignRight, "0.0");
    p.drawText(QRectF(area.left(), area.bottom() + 2, 60, 14), Qt::AlignLeft,
               QString::number(lo, 'g', 3));
    p.drawText(QRectF(area.right() - 60, area.bottom() + 2, 60, 14), Qt::AlignRight,
               QString::number(hi, 'g', 3));
    p.drawText(QRectF(area.left(), area.bottom() + 12, area.width(), 16), Qt::AlignCenter,
               "stimulus level  (points: proportion correct; line: fit)");
    if (fit_) {
      QPainterPath curve;
      for (int i = 0; i <= 200; ++i) {
        const double x = lo + (hi - lo) * i / 200.0;
        if (fit_->shape == analysis::PsychometricShape::Weibull && x <= 0.0) {
          continue;
        }
        const double y = analysis::psychometricValue(fit_->shape, x, fit_->mu, fit_->sigma,
                                                     fit_->guess, fit_->lapse);
        curve.elementCount() == 0 ? curve.moveTo(map(x, y)) : curve.lineTo(map(x, y));
      }
      p.setPen(QPen(QColor(214, 39, 40), 2));
      p.drawPath(curve);
    }
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(31, 119, 180));
    for (const auto& [x, y] : points_) {
      p.drawEllipse(map(x, y), 4, 4);
    }
  }

private:
  std::vector<std::pair<double, double>> points_;
  std::optional<Fit> fit_;
};

// ---- the console ------------------------------------------------------------------------------

namespace {

QPushButton* button(const QString& text, QWidget* parent) {
  auto* b = new QPushButton(text, parent);
  b->setAutoDefault(false);
  return b;
}

// A form row of `edit` with a Browse… button beside it; returns the button.
QPushButton* addBrowseRow(QFormLayout* form, const QString& label, QLineEdit* edit) {
  auto* browse = button("Browse…", edit->parentWidget());
  auto* row = new QHBoxLayout;
  row->addWidget(edit);
  row->addWidget(browse);
  form->addRow(label, row);
  return browse;
}

QString q(const std::string& text) {
  return QString::fromStdString(text);
}

std::string minutesText(double seconds) {
  const int s = static_cast<int>(std::lround(seconds));
  return fmt::format("{}:{:02d}", s / 60, s % 60);
}

} // namespace

ConsoleWindow::ConsoleWindow(ConsoleServices services, QWidget* parent)
    : QWidget(parent), services_(std::move(services)) {
  setWindowTitle("depthcue console");
  auto* layout = new QHBoxLayout(this);
  auto* left = new QVBoxLayout;
  auto* right = new QVBoxLayout;
  layout->addLayout(left, 1);
  layout->addLayout(right, 1);

  auto* setup = new QGroupBox("Session", this);
  auto* form = new QFormLayout(setup);
  protocolEdit_ = new QLineEdit(setup);
  auto* browse = addBrowseRow(form, "Protocol", protocolEdit_);
  recent_ = new QComboBox(setup);
  recent_->addItem("(recent protocols)");
  for (const QString& path : QSettings("depthcue", "console").value("recent").toStringList()) {
    recent_->addItem(path);
  }
  form->addRow("Recent", recent_);
  validation_ = new QLabel("no protocol loaded", setup);
  validation_->setWordWrap(true);
  validation_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  form->addRow("", validation_);
  subjectEdit_ = new QLineEdit(setup);
  form->addRow("Subject ID", subjectEdit_);
  subjectState_ = new QLabel(setup);
  subjectState_->setWordWrap(true);
  resume_ = new QCheckBox("resume this subject's session", setup);
  resume_->setEnabled(false);
  form->addRow("", subjectState_);
  form->addRow("", resume_);
  displayEdit_ = new QLineEdit(setup);
  displayEdit_->setPlaceholderText("the protocol's display");
  auto* browseDisplayButton = addBrowseRow(form, "Display file", displayEdit_);
  screen_ = new QComboBox(setup);
  const QList<QScreen*> screens = QGuiApplication::screens();
  for (int i = 0; i < screens.size(); ++i) {
    const QRect g = screens[i]->geometry();
    screen_->addItem(
        QString("%1: %2 (%3x%4)").arg(i).arg(screens[i]->name()).arg(g.width()).arg(g.height()));
  }
  auto* identify = button("Identify", setup);
  auto* screenRow = new QHBoxLayout;
  screenRow->addWidget(screen_, 1);
  screenRow->addWidget(identify);
  form->addRow("Subject screen", screenRow);
  observer_ = new QComboBox(setup);
  observer_->addItems({"human", "model"});
  form->addRow("Observer", observer_);
  windowed_ = new QCheckBox("windowed subject window (pilot; not full screen)", setup);
  form->addRow("", windowed_);
  outputEdit_ = new QLineEdit("results", setup);
  auto* browseOut = button("Browse…", setup);
  auto* outRow = new QHBoxLayout;
  outRow->addWidget(outputEdit_);
  outRow->addWidget(browseOut);
  form->addRow("Output folder", outRow);
  left->addWidget(setup);

  auto* controls = new QHBoxLayout;
  startButton_ = button("Start", this);
  pauseButton_ = button("Pause", this);
  resumeButton_ = button("Resume", this);
  abortButton_ = button("Abort", this);
  for (QPushButton* b : {startButton_, pauseButton_, resumeButton_, abortButton_}) {
    controls->addWidget(b);
  }
  left->addLayout(controls);
  status_ = new QLabel(this);
  status_->setWordWrap(true);
  left->addWidget(status_);
  summary_ = new QLabel(this);
  summary_->setWordWrap(true);
  left->addWidget(summary_);
  analyzeButton_ = button("Analyze the output folder", this);
  left->addWidget(analyzeButton_);
  analysis_ = new QPlainTextEdit(this);
  analysis_->setReadOnly(true);
  analysis_->setFont(QFont("DejaVu Sans Mono", 8));
  analysis_->setMinimumHeight(220);
  left->addWidget(analysis_, 1);

  auto* live = new QGroupBox("Progress", this);
  auto* liveLayout = new QVBoxLayout(live);
  progress_ = new QLabel("not running", live);
  progress_->setWordWrap(true);
  liveLayout->addWidget(progress_);
  conditions_ = new QTableWidget(0, 3, live);
  conditions_->setHorizontalHeaderLabels({"condition", "trials", "% correct"});
  conditions_->horizontalHeader()->setStretchLastSection(true);
  conditions_->verticalHeader()->hide();
  liveLayout->addWidget(conditions_, 1);
  tracks_ = new TrackPlot(live);
  liveLayout->addWidget(tracks_);
  right->addWidget(live, 1);
  psychometric_ = new PsychometricPlot(this);
  right->addWidget(psychometric_);

  connect(browse, &QPushButton::clicked, this, &ConsoleWindow::browseProtocol);
  connect(browseDisplayButton, &QPushButton::clicked, this, &ConsoleWindow::browseDisplay);
  connect(browseOut, &QPushButton::clicked, this, &ConsoleWindow::browseOutput);
  connect(protocolEdit_, &QLineEdit::editingFinished, this,
          [this] { loadProtocol(protocolEdit_->text()); });
  connect(displayEdit_, &QLineEdit::editingFinished, this,
          [this] { loadProtocol(protocolEdit_->text()); });
  connect(recent_, &QComboBox::activated, this, [this](int index) {
    if (index > 0) {
      loadProtocol(recent_->itemText(index));
    }
  });
  connect(subjectEdit_, &QLineEdit::textChanged, this, &ConsoleWindow::refreshSubjectState);
  connect(outputEdit_, &QLineEdit::editingFinished, this, &ConsoleWindow::refreshSubjectState);
  connect(identify, &QPushButton::clicked, this, &ConsoleWindow::identifyScreens);
  connect(startButton_, &QPushButton::clicked, this, [this] { start(); });
  connect(pauseButton_, &QPushButton::clicked, this, &ConsoleWindow::pauseSession);
  connect(resumeButton_, &QPushButton::clicked, this, &ConsoleWindow::resumeSession);
  connect(abortButton_, &QPushButton::clicked, this, &ConsoleWindow::abortSession);
  connect(analyzeButton_, &QPushButton::clicked, this, &ConsoleWindow::analyze);
  updateButtons();
  resize(1200, 880);
}

ConsoleWindow::~ConsoleWindow() {
  session_.reset();
  window_.reset();
}

void ConsoleWindow::browseProtocol() {
  const QString path = QFileDialog::getOpenFileName(this, "Protocol", protocolEdit_->text(),
                                                    "depthcue protocols (*.xml)");
  if (!path.isEmpty()) {
    loadProtocol(path);
  }
}

void ConsoleWindow::browseDisplay() {
  const QString path = QFileDialog::getOpenFileName(this, "Display file", displayEdit_->text(),
                                                    "depthcue displays (*.xml)");
  if (!path.isEmpty()) {
    displayEdit_->setText(path);
    loadProtocol(protocolEdit_->text());
  }
}

void ConsoleWindow::browseOutput() {
  const QString path =
      QFileDialog::getExistingDirectory(this, "Output folder", outputEdit_->text());
  if (!path.isEmpty()) {
    setOutputFolder(path);
  }
}

void ConsoleWindow::rememberRecent(const QString& path) {
  QSettings settings("depthcue", "console");
  QStringList recent = settings.value("recent").toStringList();
  recent.removeAll(path);
  recent.prepend(path);
  while (recent.size() > 8) {
    recent.removeLast();
  }
  settings.setValue("recent", recent);
  recent_->clear();
  recent_->addItem("(recent protocols)");
  recent_->addItems(recent);
}

void ConsoleWindow::loadProtocol(const QString& path) {
  protocolEdit_->setText(path);
  protocol_.reset();
  controller_.reset();
  try {
    const std::optional<std::string> display =
        displayEdit_->text().isEmpty() ? std::nullopt
                                       : std::optional(displayEdit_->text().toStdString());
    protocols::Protocol protocol = experiments::loadProtocolOn(path.toStdString(), display);
    std::unique_ptr<experiments::Controller> controller =
        experiments::configuredController(protocol);
    const experiments::TrialPlan plan = experiments::planTrials(protocol, 1);
    std::size_t practice = 0;
    for (const experiments::PlannedTrial& t : plan.trials) {
      practice += t.practice ? 1 : 0;
    }
    plannedTrials_ = plan.trials.size();
    const double expectedS = experiments::expectedSessionS(protocol, plan);
    validation_->setStyleSheet("color: #1a7f37;");
    validation_->setText(q(fmt::format(
        "valid: {} ({}), display '{}' ({}); {} trials ({} practice, {} blocks); exposure {} "
        "frames ({:.1f} ms at {:.4g} Hz); expected duration about {} min",
        protocol.name(), controller->info().displayName, protocol.display().name(),
        protocols::displayKindName(protocol.display().kind()), plan.trials.size(), practice,
        plan.blockCount, plan.exposure.frames, plan.exposure.shownMs, plan.exposure.refreshHz,
        minutesText(expectedS))));
    protocol_.emplace(std::move(protocol));
    controller_ = std::move(controller);
    rememberRecent(path);
  } catch (const Error& e) {
    validation_->setStyleSheet("color: #b42318;");
    validation_->setText(q(e.what()));
  }
  refreshSubjectState();
  updateButtons();
}

fs::path ConsoleWindow::sessionFileFor(const std::string& subject) const {
  return fs::path(outputEdit_->text().toStdString()) /
         (experiments::sessionStem(*protocol_, subject) + ".csv");
}

QString ConsoleWindow::suggestedSubject() const {
  if (!protocol_) {
    return {};
  }
  // The next number after the highest S<n> with a session file in the output folder.
  int highest = 0;
  std::error_code ec;
  const fs::path folder(outputEdit_->text().toStdString());
  const std::string prefix = experiments::sessionStem(*protocol_, "S");
  for (const auto& entry : fs::directory_iterator(folder, ec)) {
    const std::string name = entry.path().filename().string();
    std::smatch m;
    static const std::regex pattern(R"(^(.*)_S(\d+)\.csv$)");
    if (std::regex_match(name, m, pattern) && m[1].str() + "_S" == prefix) {
      highest = std::max(highest, std::stoi(m[2].str()));
    }
  }
  return QString("S%1").arg(highest + 1, 2, 10, QChar('0'));
}

void ConsoleWindow::refreshSubjectState() {
  if (!protocol_) {
    subjectState_->clear();
    resume_->setEnabled(false);
    return;
  }
  if (subjectEdit_->text().isEmpty()) {
    subjectEdit_->setText(suggestedSubject());
    return; // textChanged calls back
  }
  const std::string subject = subjectEdit_->text().toStdString();
  try {
    experiments::subjectNumberFromId(subject);
  } catch (const Error& e) {
    subjectState_->setText(q(e.what()));
    resume_->setEnabled(false);
    updateButtons();
    return;
  }
  const fs::path file = sessionFileFor(subject);
  std::error_code ec;
  if (fs::exists(file, ec)) {
    std::size_t rows = 0;
    try {
      rows = results::readCsvFile(file).rowCount();
    } catch (const Error&) {
      // A torn or foreign file: the resume itself will say what is wrong with it.
    }
    subjectState_->setText(q(fmt::format(
        "{} exists ({} trial(s) recorded): tick resume to continue it, or choose another ID "
        "(suggested: {})",
        file.string(), rows, suggestedSubject().toStdString())));
    resume_->setEnabled(true);
  } else {
    subjectState_->setText(q(fmt::format("new session: {}", file.string())));
    resume_->setChecked(false);
    resume_->setEnabled(false);
  }
  updateButtons();
}

void ConsoleWindow::identifyScreens() {
  const QList<QScreen*> screens = QGuiApplication::screens();
  for (int i = 0; i < screens.size(); ++i) {
    // Owned by the console (a window of its own all the same), so none outlives it.
    auto* label = new QLabel(QString::number(i), this);
    label->setAttribute(Qt::WA_DeleteOnClose);
    label->setWindowFlags(Qt::FramelessWindowHint | Qt::WindowStaysOnTopHint | Qt::Tool);
    label->setAlignment(Qt::AlignCenter);
    label->setStyleSheet("background: #202020; color: white; font-size: 200px;");
    const QRect g = screens[i]->geometry();
    label->setGeometry(g.center().x() - 150, g.center().y() - 150, 300, 300);
    label->show();
    QTimer::singleShot(2000, label, &QWidget::close);
  }
}

void ConsoleWindow::setDisplayFile(const QString& path) {
  displayEdit_->setText(path);
  if (!protocolEdit_->text().isEmpty()) {
    loadProtocol(protocolEdit_->text());
  }
}

void ConsoleWindow::setSubject(const QString& id) {
  subjectEdit_->setText(id);
}
void ConsoleWindow::setOutputFolder(const QString& folder) {
  outputEdit_->setText(folder);
  refreshSubjectState();
}
void ConsoleWindow::setObserver(const QString& observer) {
  observer_->setCurrentText(observer);
}
void ConsoleWindow::setWindowedSubject(bool windowed) {
  windowed_->setChecked(windowed);
}
void ConsoleWindow::setResume(bool resume) {
  resume_->setChecked(resume);
}

bool ConsoleWindow::start() {
  if (session_ && !session_->finished()) {
    return false;
  }
  const auto refuse = [this](const std::string& why) {
    status_->setStyleSheet("color: #b42318;");
    status_->setText(q(why));
    return false;
  };
  if (!protocol_) {
    return refuse("load a valid protocol first");
  }
  const std::string subject = subjectEdit_->text().toStdString();
  const fs::path file = sessionFileFor(subject);
  std::error_code ec;
  const bool exists = fs::exists(file, ec);
  if (exists && !resume_->isChecked()) {
    return refuse(fmt::format("subject {} already has a session file ({}): tick resume to "
                              "continue it, or choose another ID",
                              subject, file.string()));
  }
  experiments::SessionOptions options;
  options.subjectId = subject;
  options.outDir = outputEdit_->text().toStdString();
  if (exists) {
    options.resumeFile = file;
  }
  options.depthcueVersion = services_.depthcueVersion;
  options.gitSha = services_.gitSha;
  try {
    session_.reset();
    window_.reset();
    model_.reset();
    if (observer_->currentText() == "model") {
      model_ = std::make_unique<experiments::ModelObserver>(*protocol_, protocol_->display().kind(),
                                                            subject);
    }
    SubjectWindowOptions windowOptions;
    const QList<QScreen*> screens = QGuiApplication::screens();
    if (screen_->currentIndex() >= 0 && screen_->currentIndex() < screens.size()) {
      windowOptions.screen = screens[screen_->currentIndex()];
    }
    windowOptions.fullScreen = !windowed_->isChecked();
    windowOptions.lightField = LightFieldView::Pilot;
    window_ = std::make_unique<SubjectWindow>(protocol_->display(), windowOptions);
    window_->open();
    session_ =
        std::make_unique<HumanSession>(*protocol_, *controller_, options, *window_, model_.get());
    connect(session_.get(), &HumanSession::trialRecorded, this, &ConsoleWindow::onTrial);
    connect(session_.get(), &HumanSession::sessionFinished, this, &ConsoleWindow::onFinished);
    connect(session_.get(), &HumanSession::sessionFailed, this, &ConsoleWindow::onFailed);
    connect(session_.get(), &HumanSession::pausedChanged, this, [this] { updateButtons(); });
    session_->start();
  } catch (const std::exception& e) {
    session_.reset();
    window_.reset();
    return refuse(e.what());
  }
  perCondition_.clear();
  conditions_->setRowCount(0);
  tracks_->clear();
  droppedFrames_ = 0;
  doneAtStart_ = session_->result().rowsResumed;
  elapsed_.start();
  status_->setStyleSheet("");
  std::string text =
      fmt::format("running: {}{}", session_->result().resultsFile.string(),
                  exists ? fmt::format(" (resumed after {} trial(s))", doneAtStart_) : "");
  for (const std::string& w : window_->timing().warnings) {
    text += "\nwarning: " + w;
  }
  status_->setText(q(text));
  progress_->setText(q(fmt::format("trial {} of {}", doneAtStart_, plannedTrials_)));
  summary_->clear();
  updateButtons();
  return true;
}

void ConsoleWindow::onTrial(const TrialReport& r) {
  if (r.correct) {
    auto& [correct, scored] = perCondition_[r.condition.empty() ? "(all)" : r.condition];
    correct += *r.correct ? 1 : 0;
    ++scored;
  }
  droppedFrames_ += r.framesDropped.value_or(0);
  if (!r.adaptiveTrack.empty() && r.level) {
    tracks_->add(r.adaptiveTrack, *r.level);
  }
  conditions_->setRowCount(static_cast<int>(perCondition_.size()));
  int row = 0;
  for (const auto& [condition, counts] : perCondition_) {
    conditions_->setItem(row, 0, new QTableWidgetItem(q(condition)));
    conditions_->setItem(row, 1, new QTableWidgetItem(QString::number(counts.second)));
    conditions_->setItem(row, 2,
                         new QTableWidgetItem(QString::number(
                             100.0 * counts.first / std::max(counts.second, 1), 'f', 1)));
    ++row;
  }
  const double elapsedS = static_cast<double>(elapsed_.elapsed()) / 1000.0;
  const std::size_t doneNow = r.trialsInFile - doneAtStart_;
  const std::size_t left = r.plannedTrials > r.trialsInFile ? r.plannedTrials - r.trialsInFile : 0;
  const double remainingS =
      doneNow > 0 ? elapsedS / static_cast<double>(doneNow) * static_cast<double>(left) : 0.0;
  progress_->setText(q(fmt::format(
      "trial {} of {}   {}   {}\nlast answer: {}{}{}\nelapsed {}   remaining about {}   "
      "dropped frames {}",
      r.trialsInFile, r.plannedTrials, r.practice ? "practice" : fmt::format("block {}", r.block),
      r.condition, r.response, r.correct ? (*r.correct ? " (correct)" : " (wrong)") : "",
      r.reactionTimeMs ? fmt::format(", {:.0f} ms", *r.reactionTimeMs) : "", minutesText(elapsedS),
      minutesText(remainingS), droppedFrames_)));
}

void ConsoleWindow::onFinished(bool aborted) {
  const experiments::SessionResult& result = session_->result();
  const std::size_t rows = result.rowsResumed + result.rowsWritten;
  int correct = 0;
  int scored = 0;
  for (const auto& [condition, counts] : perCondition_) {
    correct += counts.first;
    scored += counts.second;
  }
  std::string text =
      aborted ? fmt::format("aborted after {} trial(s); every answer is kept in {}. To resume, "
                            "keep subject {} and tick resume, then Start.",
                            rows, result.resultsFile.string(), subjectEdit_->text().toStdString())
              : fmt::format("complete: {} trial(s) in {}", rows, result.resultsFile.string());
  if (scored > 0) {
    text += fmt::format("; this run {} of {} correct ({:.1f} %)", correct, scored,
                        100.0 * correct / scored);
  }
  text += fmt::format("; dropped frames {}; provenance {}", droppedFrames_,
                      result.sidecarFile.string());
  // Each adaptive track's threshold, the number the session was run for.
  for (const experiments::TrackSummary& track : result.tracks) {
    text += '\n';
    text += experiments::trackSummaryLine(track);
  }
  summary_->setText(q(text));
  status_->setText(aborted ? "aborted" : "session complete");
  if (window_) {
    window_->close();
  }
  refreshSubjectState();
  updateButtons();
  emit sessionEnded(aborted);
}

void ConsoleWindow::onFailed(const QString& message) {
  status_->setStyleSheet("color: #b42318;");
  status_->setText("the session stopped: " + message);
  if (window_) {
    window_->close();
  }
  updateButtons();
  emit sessionEnded(true);
}

void ConsoleWindow::pauseSession() {
  if (session_) {
    session_->pause();
  }
}
void ConsoleWindow::resumeSession() {
  if (session_) {
    session_->resume();
  }
}
void ConsoleWindow::abortSession() {
  if (session_) {
    session_->abort();
  }
}

void ConsoleWindow::analyze() {
  const fs::path folder(outputEdit_->text().toStdString());
  std::vector<std::string> files;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(folder, ec)) {
    if (entry.path().extension() == ".csv") {
      files.push_back(entry.path().string());
    }
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) {
    analysis_->setPlainText(q(fmt::format("no session files in {}", folder.string())));
    return;
  }
  std::string text;
  std::vector<std::pair<double, double>> points;
  std::optional<PsychometricPlot::Fit> fit;
  const std::vector<results::RowFilter> mainTrials = {{"practice", "0"}};
  std::optional<results::Table> pooled;
  try {
    pooled = results::poolCsvFiles(files);
  } catch (const Error& e) {
    analysis_->setPlainText(q(e.what()));
    return;
  }
  // The ANOVA: correct by the protocol's first factor (or the stimulus level).
  const std::string factor = protocol_ && !protocol_->factors().empty()
                                 ? protocol_->factors().front().name
                                 : std::string("stimulus_level");
  try {
    text += reports::render(reports::oneWayReport(*pooled, "correct", factor, mainTrials, {}),
                            reports::Format::Text);
  } catch (const std::exception& e) { // nothing may escape into Qt's event loop
    text += fmt::format("ANOVA: {}\n", e.what());
  }
  try {
    reports::FitRequest request;
    request.level = "stimulus_level";
    request.correct = "correct";
    const reports::FitReport report = reports::fitReport(*pooled, request, mainTrials);
    text += "\n" + reports::render(report, reports::Format::Text);
    const analysis::PsychometricFit& f = report.fits.at(0).fit;
    fit = PsychometricPlot::Fit{request.options.shape, f.mu, f.sigma, f.guess, f.lapse};
    // The plotted points: proportion correct per stimulus level.
    const reports::OneWayReport levels =
        reports::oneWayReport(*pooled, "correct", "stimulus_level", mainTrials, {});
    for (const analysis::GroupDescriptives& g : levels.groups) {
      if (const auto level = parseDouble(g.name)) {
        points.emplace_back(*level, g.mean);
      }
    }
  } catch (const std::exception& e) {
    text += fmt::format("\npsychometric fit: {}\n", e.what());
  }
  analysis_->setPlainText(q(text));
  psychometric_->set(std::move(points), fit);
}

void ConsoleWindow::updateButtons() {
  const bool running = session_ && !session_->finished();
  startButton_->setEnabled(!running && protocol_.has_value());
  pauseButton_->setEnabled(running && !session_->paused());
  resumeButton_->setEnabled(running && session_->paused());
  abortButton_->setEnabled(running);
  analyzeButton_->setEnabled(!running);
}

std::map<std::string, std::size_t> ConsoleWindow::trackPoints() const {
  return tracks_->counts();
}

QString ConsoleWindow::validationText() const {
  return validation_->text();
}
QString ConsoleWindow::statusText() const {
  return status_->text();
}
QString ConsoleWindow::progressText() const {
  return progress_->text();
}
QString ConsoleWindow::summaryText() const {
  return summary_->text();
}
QString ConsoleWindow::analysisText() const {
  return analysis_->toPlainText();
}

} // namespace depthcue::gui
