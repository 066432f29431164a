#pragma once

// The experimenter console (Qt Widgets), on the experimenter's screen: pick a protocol (file
// dialog or the recent list) and see it validated — errors with their file:line:column, or
// its trials and expected duration; the subject ID (the next free one suggested; an ID whose
// session file exists is refused unless "resume" is ticked); the display file; the subject's
// screen (Identify flashes each screen's number); human or model observer; the output folder.
// Start opens the subject window and steps the session; the console follows it live: trial i
// of N, block, condition, the last answer, percent correct per condition, the adaptive tracks
// as a plot, elapsed and remaining time, dropped frames; Pause, Resume, Abort. At the end:
// the session summary and Analyze, which pools the output folder into the reports `depthcue
// analyze` prints (the same depthcue::reports calls), so the console computes nothing the
// command line does not.

#include "depthcue/experiments/controller.hpp"
#include "depthcue/experiments/observer.hpp"
#include "depthcue/gui/human_session.hpp"
#include "depthcue/gui/subject_window.hpp"
#include "depthcue/protocols/protocol.hpp"

#include <QElapsedTimer>
#include <QWidget>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QPlainTextEdit;
class QPushButton;
class QTableWidget;

namespace depthcue::gui {

struct ConsoleServices {
  std::string depthcueVersion;
  std::string gitSha;
};

class TrackPlot;
class PsychometricPlot;

class ConsoleWindow final : public QWidget {
  Q_OBJECT
public:
  explicit ConsoleWindow(ConsoleServices services, QWidget* parent = nullptr);
  ~ConsoleWindow() override;

  // What the buttons and fields do, callable by tests and by the command line's arguments.
  void loadProtocol(const QString& path);
  void setDisplayFile(const QString& path); // "" for the protocol's own; reloads the protocol
  void setSubject(const QString& id);
  void setOutputFolder(const QString& folder);
  void setObserver(const QString& observer); // "human" or "model"
  void setWindowedSubject(bool windowed);    // a window of the image's size, not full screen
  void setResume(bool resume);
  bool start(); // false (and the status line says why) when the session cannot start
  void pauseSession();
  void resumeSession();
  void abortSession();
  void analyze();
  void identifyScreens(); // flashes each screen's index for 2 s

  // What the console shows, for tests.
  QString validationText() const;
  QString statusText() const;
  QString progressText() const;
  QString summaryText() const;
  QString analysisText() const;
  QString suggestedSubject() const;
  bool protocolValid() const { return controller_ != nullptr; }
  // Points in the adaptive-track plot, per track.
  std::map<std::string, std::size_t> trackPoints() const;
  HumanSession* session() const { return session_.get(); }
  SubjectWindow* subjectWindow() const { return window_.get(); }

signals:
  void sessionEnded(bool aborted);

private:
  void browseProtocol();
  void browseDisplay();
  void browseOutput();
  void refreshSubjectState();
  void onTrial(const TrialReport& report);
  void onFinished(bool aborted);
  void onFailed(const QString& message);
  void updateButtons();
  void rememberRecent(const QString& path);
  std::filesystem::path sessionFileFor(const std::string& subject) const;

  ConsoleServices services_;
  std::optional<protocols::Protocol> protocol_;
  std::unique_ptr<experiments::Controller> controller_;
  std::unique_ptr<experiments::Observer> model_;
  std::unique_ptr<SubjectWindow> window_;
  std::unique_ptr<HumanSession> session_;
  QElapsedTimer elapsed_;
  int droppedFrames_ = 0;
  std::map<std::string, std::pair<int, int>> perCondition_; // correct, scored
  std::size_t plannedTrials_ = 0;
  std::size_t doneAtStart_ = 0;

  QLineEdit* protocolEdit_;
  QComboBox* recent_;
  QLabel* validation_;
  QLineEdit* subjectEdit_;
  QLabel* subjectState_;
  QCheckBox* resume_;
  QLineEdit* displayEdit_;
  QComboBox* screen_;
  QComboBox* observer_;
  QCheckBox* windowed_;
  QLineEdit* outputEdit_;
  QPushButton* startButton_;
  QPushButton* pauseButton_;
  QPushButton* resumeButton_;
  QPushButton* abortButton_;
  QPushButton* analyzeButton_;
  QLabel* status_;
  QLabel* progress_;
  QTableWidget* conditions_;
  TrackPlot* tracks_;
  QLabel* summary_;
  QPlainTextEdit* analysis_;
  PsychometricPlot* psychometric_;
};

} // namespace depthcue::gui
