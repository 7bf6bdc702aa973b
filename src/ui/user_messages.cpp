#include "user_messages.h"

#include <QObject>
#include <new>

#include "mesh/errors.h"
#include "render_error.h"

namespace vp {

QString userMessage(const std::exception& error) {
    const QString what = QString::fromStdString(error.what());
    if (dynamic_cast<const IoError*>(&error))
        return QObject::tr("The file could not be read or written.\n%1").arg(what);
    if (dynamic_cast<const InvalidInputError*>(&error))
        return QObject::tr("The input cannot be used.\n%1").arg(what);
    if (dynamic_cast<const TopologyError*>(&error))
        return QObject::tr("The scan's surface is not suitable for this step.\n%1").arg(what);
    if (dynamic_cast<const SolverError*>(&error))
        return QObject::tr("The computation did not converge.\n%1").arg(what);
    if (dynamic_cast<const CancelledError*>(&error)) return QObject::tr("Cancelled.");
    if (dynamic_cast<const RenderError*>(&error))
        return QObject::tr("The viewport cannot draw the scan (OpenGL 3.3 core is needed).\n%1")
            .arg(what);
    if (dynamic_cast<const std::bad_alloc*>(&error))
        return QObject::tr("There is not enough memory for this scan.");
    return QObject::tr("Unexpected error: %1").arg(what);
}

}  // namespace vp
