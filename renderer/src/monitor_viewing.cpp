#include "depthcue/renderer/monitor_viewing.hpp"

#include <cmath>

namespace depthcue::renderer {

MonitorViewing monitorViewing(const protocols::MonitorDisplay& monitor) {
  MonitorViewing viewing;
  viewing.pixelPitchMm = {monitor.widthMm / monitor.widthPx, monitor.heightMm / monitor.heightPx};
  const double d = monitor.viewingDistanceMm;
  viewing.screenAngleRad = {2.0 * std::atan(monitor.widthMm / 2.0 / d),
                            2.0 * std::atan(monitor.heightMm / 2.0 / d)};
  viewing.centrePixelAngleRad = 2.0 * std::atan(viewing.pixelPitchMm.x / 2.0 / d);
  return viewing;
}

} // namespace depthcue::renderer
