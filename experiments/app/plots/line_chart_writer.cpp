#include "depthcue/plots/line_chart_writer.hpp"

#include "depthcue/core/atomic_file.hpp"
#include "depthcue/core/error.hpp"

#include <QApplication>
#include <QBuffer>
#include <QColor>
#include <QGraphicsScene>
#include <QPainter>
#include <QPen>
#include <QSvgGenerator>
#include <QtCharts/QAreaSeries>
#include <QtCharts/QCategoryAxis>
#include <QtCharts/QChart>
#include <QtCharts/QLegend>
#include <QtCharts/QLegendMarker>
#include <QtCharts/QLineSeries>
#include <QtCharts/QScatterSeries>
#include <QtCharts/QValueAxis>
#include <cmath>
#include <fmt/format.h>
#include <memory>

namespace depthcue::plots {

namespace {

// Qt Charts needs a QApplication; plots are files, so without one an offscreen one is made
// and kept for the life of the process.
void ensureApplication() {
  if (QCoreApplication::instance() != nullptr) {
    return;
  }
  static int argc = 3;
  static char arg0[] = "depthcue";
  static char arg1[] = "-platform";
  static char arg2[] = "offscreen";
  static char* argv[] = {arg0, arg1, arg2, nullptr};
  // Deleted before main returns (FrontEnds::closeWindowSystem), as the GUI's is.
  new QApplication(argc, argv);
}

// The Qt series of `s`, its points filled in (the chart parents a band's edge lines).
QAbstractSeries* makeSeries(const app::LineSeries& s, QChart* chart) {
  const std::size_t n = std::min(s.x.size(), s.y.size());
  QAbstractSeries* series = nullptr;
  switch (s.style) {
  case app::SeriesStyle::Line: {
    auto* line = new QLineSeries();
    for (std::size_t i = 0; i < n; ++i) {
      line->append(s.x[i], s.y[i]);
    }
    series = line;
    break;
  }
  case app::SeriesStyle::Dots:
  case app::SeriesStyle::Rings: {
    auto* dots = new QScatterSeries();
    for (std::size_t i = 0; i < n; ++i) {
      dots->append(s.x[i], s.y[i]);
    }
    series = dots;
    break;
  }
  case app::SeriesStyle::ErrorBars: // drawn as one line per bar (makeScene)
  case app::SeriesStyle::Band: {
    auto* low = new QLineSeries(chart);
    auto* high = new QLineSeries(chart);
    for (std::size_t i = 0; i < n && i < s.yHigh.size(); ++i) {
      low->append(s.x[i], s.y[i]);
      high->append(s.x[i], s.yHigh[i]);
    }
    series = new QAreaSeries(high, low);
    break;
  }
  }
  series->setName(QString::fromStdString(s.name));
  return series;
}

// Colours and marks of `s` on its series. Called after QChart::addSeries, which applies the
// chart theme's colours and would overwrite these.
void styleSeries(QAbstractSeries* series, const app::LineSeries& s) {
  const bool themed = s.color.empty();
  const QColor given(QString::fromStdString(s.color));
  switch (s.style) {
  case app::SeriesStyle::Line: {
    auto* line = static_cast<QLineSeries*>(series);
    QPen pen = line->pen();
    if (!themed) {
      pen.setColor(given);
    }
    if (s.widthPx > 0.0) {
      pen.setWidthF(s.widthPx);
    }
    if (s.emphasised) {
      pen.setWidthF(2.5);
      pen.setStyle(Qt::DashLine);
    }
    line->setPen(pen);
    break;
  }
  case app::SeriesStyle::Dots:
  case app::SeriesStyle::Rings: {
    auto* dots = static_cast<QScatterSeries*>(series);
    const QColor color = themed ? QColor(Qt::black) : given;
    dots->setMarkerShape(QScatterSeries::MarkerShapeCircle);
    if (s.style == app::SeriesStyle::Dots) {
      dots->setMarkerSize(9.0);
      dots->setColor(color);
      dots->setBorderColor(color);
    } else {
      // Larger than a dot, so it circles the dot drawn at the same point.
      dots->setMarkerSize(17.0);
      dots->setBrush(Qt::NoBrush);
      dots->setPen(QPen(color, 1.5));
    }
    break;
  }
  case app::SeriesStyle::ErrorBars:
  case app::SeriesStyle::Band: {
    auto* band = static_cast<QAreaSeries*>(series);
    QColor color = themed ? QColor(70, 130, 180) : given;
    band->setPen(QPen(color, 1.0));
    color.setAlphaF(0.25);
    band->setBrush(color);
    break;
  }
  }
}

// The chart laid out at the output size in a scene of its own (a QChartView that is never
// shown would not lay it out).
std::unique_ptr<QGraphicsScene> makeScene(const app::LineChart& spec, int widthPx, int heightPx) {
  auto* chart = new QChart();
  chart->setTitle(QString::fromStdString(spec.title));
  QAbstractAxis* xAxisBase = nullptr;
  QValueAxis* xValues = nullptr;
  if (spec.xLabels.empty()) {
    xValues = new QValueAxis();
    xAxisBase = xValues;
  } else {
    auto* categories = new QCategoryAxis();
    for (std::size_t i = 0; i < spec.xLabels.size(); ++i) {
      categories->append(QString::fromStdString(spec.xLabels[i]), static_cast<double>(i) + 1.5);
    }
    categories->setStartValue(0.5);
    categories->setLabelsPosition(QCategoryAxis::AxisLabelsPositionCenter);
    categories->setRange(0.5, static_cast<double>(spec.xLabels.size()) + 0.5);
    xAxisBase = categories;
  }
  QAbstractAxis* xAxis = xAxisBase;
  auto* yAxis = new QValueAxis();
  xAxis->setTitleText(QString::fromStdString(spec.xTitle));
  yAxis->setTitleText(QString::fromStdString(spec.yTitle));
  chart->addAxis(xAxis, Qt::AlignBottom);
  chart->addAxis(yAxis, Qt::AlignLeft);
  double xMin = INFINITY, xMax = -INFINITY, yMin = INFINITY, yMax = -INFINITY;
  for (const app::LineSeries& s : spec.series) {
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      xMin = std::min(xMin, s.x[i]);
      xMax = std::max(xMax, s.x[i]);
      yMin = std::min(yMin, s.y[i]);
      yMax = std::max(yMax, i < s.yHigh.size() ? std::max(s.y[i], s.yHigh[i]) : s.y[i]);
    }
    if (s.style == app::SeriesStyle::Dots && !s.sizes.empty()) {
      // One series per point, each its own marker size (Qt 6.4's per-point configuration
      // draws the points of a scatter series out of place when their sizes differ).
      for (std::size_t i = 0; i < s.x.size() && i < s.y.size() && i < s.sizes.size(); ++i) {
        app::LineSeries one = s;
        one.x = {s.x[i]};
        one.y = {s.y[i]};
        one.sizes.clear();
        auto* dot = static_cast<QScatterSeries*>(makeSeries(one, chart));
        chart->addSeries(dot);
        styleSeries(dot, one);
        dot->setMarkerSize(s.sizes[i]);
        dot->attachAxis(xAxis);
        dot->attachAxis(yAxis);
        if (i > 0 || !s.inLegend) {
          chart->legend()->markers(dot).front()->setVisible(false);
        }
      }
      continue;
    }
    if (s.style == app::SeriesStyle::ErrorBars) {
      // One two-point line per bar, the first one named in the legend.
      for (std::size_t i = 0; i < s.x.size() && i < s.y.size() && i < s.yHigh.size(); ++i) {
        auto* bar = new QLineSeries();
        bar->append(s.x[i], s.y[i]);
        bar->append(s.x[i], s.yHigh[i]);
        bar->setName(QString::fromStdString(s.name));
        chart->addSeries(bar);
        app::LineSeries look = s;
        look.style = app::SeriesStyle::Line;
        styleSeries(bar, look);
        bar->attachAxis(xAxis);
        bar->attachAxis(yAxis);
        if (i > 0 || !s.inLegend) {
          chart->legend()->markers(bar).front()->setVisible(false);
        }
      }
      continue;
    }
    QAbstractSeries* series = makeSeries(s, chart);
    chart->addSeries(series);
    styleSeries(series, s);
    series->attachAxis(xAxis);
    series->attachAxis(yAxis);
    if (!s.inLegend) {
      for (QLegendMarker* marker : chart->legend()->markers(series)) {
        marker->setVisible(false);
      }
    }
  }
  if (std::isfinite(xMin)) {
    if (xValues) {
      xValues->setRange(xMin, xMax > xMin ? xMax : xMin + 1.0);
      // Round ticks (0, 10, 20, ...) rather than the data's own ends.
      xValues->applyNiceNumbers();
      xValues->setLabelFormat("%.4g");
    }
    const double pad = yMax > yMin ? 0.05 * (yMax - yMin) : 1.0;
    if (spec.yLow < spec.yHigh) {
      yAxis->setRange(spec.yLow, spec.yHigh);
    } else {
      yAxis->setRange(spec.yFromZero ? std::min(0.0, yMin) : yMin - pad, yMax + pad);
      yAxis->applyNiceNumbers();
    }
    yAxis->setLabelFormat("%.4g");
  }
  chart->legend()->setAlignment(Qt::AlignRight);
  chart->setGeometry(0, 0, widthPx, heightPx);
  chart->setBackgroundBrush(Qt::white);
  auto scene = std::make_unique<QGraphicsScene>(0, 0, widthPx, heightPx);
  scene->addItem(chart); // the scene owns the chart
  return scene;
}

} // namespace

std::vector<std::filesystem::path> writeLineChart(const app::LineChart& chart,
                                                  const std::filesystem::path& directory,
                                                  const std::string& stem, int widthPx,
                                                  int heightPx) {
  ensureApplication();
  std::error_code ec;
  std::filesystem::create_directories(directory, ec);
  if (ec) {
    throw IoError(fmt::format("{}: cannot create directory: {}", directory.string(), ec.message()));
  }
  auto scene = makeScene(chart, widthPx, heightPx);
  const QRect area(0, 0, widthPx, heightPx);

  QImage image(widthPx, heightPx, QImage::Format_ARGB32);
  image.fill(Qt::white);
  {
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing);
    scene->render(&painter, QRectF(area), QRectF(area));
  }
  QByteArray png;
  QBuffer pngBuffer(&png);
  pngBuffer.open(QIODevice::WriteOnly);
  image.save(&pngBuffer, "PNG");

  QByteArray svg;
  QBuffer svgBuffer(&svg);
  QSvgGenerator generator;
  generator.setOutputDevice(&svgBuffer);
  generator.setSize(QSize(widthPx, heightPx));
  generator.setViewBox(area);
  generator.setTitle(QString::fromStdString(chart.title));
  {
    QPainter painter(&generator);
    scene->render(&painter, QRectF(area), QRectF(area));
  }

  const auto pngPath = directory / (stem + ".png");
  const auto svgPath = directory / (stem + ".svg");
  writeFileAtomically(pngPath,
                      std::string_view(png.constData(), static_cast<std::size_t>(png.size())));
  writeFileAtomically(svgPath,
                      std::string_view(svg.constData(), static_cast<std::size_t>(svg.size())));
  return {pngPath, svgPath};
}

} // namespace depthcue::plots
