#include "user_messages.h"

#include <QObject>
#include <new>

#include "mesh/errors.h"
#include "render/render_error.h"
#include "robot/errors.h"

namespace vp {

namespace {

// The core's messages begin in lower case, as a command line's do ("margin point 4 is ..."); on
// their own line in the window they begin with a capital. A message that begins with a file or
// a name ("scan.stl: line 3 ...", "/dev/ttyUSB0: ...", "tooth_8.stl") keeps it as it is.
QString sentence(QString text) {
    const QString firstWord = text.section(' ', 0, 0);
    const bool aName = firstWord.contains('.') || firstWord.contains('/') ||
                       firstWord.contains('\\') || firstWord.contains('_');
    if (!text.isEmpty() && text[0].unicode() >= 'a' && text[0].unicode() <= 'z' && !aName)
        text[0] = text[0].toUpper();
    return text;
}

}  // namespace

QString userMessage(const std::exception& error) {
    const QString what = sentence(QString::fromStdString(error.what()));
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
    if (dynamic_cast<const robot::SafetyError*>(&error))
        return QObject::tr("Refused for safety: nothing was sent.\n%1").arg(what);
    if (dynamic_cast<const robot::LinkError*>(&error))
        return QObject::tr("The link to the robot failed (cable, port, power).\n%1").arg(what);
    if (dynamic_cast<const robot::ProtocolError*>(&error))
        return QObject::tr("The device does not answer as a Dobot Magician.\n%1").arg(what);
    if (dynamic_cast<const robot::AlarmError*>(&error))
        return QObject::tr("The robot raised an alarm.\n%1").arg(what);
    if (dynamic_cast<const robot::RobotError*>(&error))
        return QObject::tr("The robot: %1").arg(QString::fromStdString(error.what()));
    if (dynamic_cast<const std::bad_alloc*>(&error))
        return QObject::tr("There is not enough memory for this scan.");
    return QObject::tr("Unexpected error: %1").arg(QString::fromStdString(error.what()));
}

QString errorDetail(const std::exception& error) {
    return sentence(QString::fromStdString(error.what()));
}

QString userMessage(std::exception_ptr error) {
    if (!error) return QString();
    try {
        std::rethrow_exception(error);
    } catch (const std::exception& e) {
        return userMessage(e);
    } catch (...) {
        return QObject::tr("Unexpected error.");
    }
}

}  // namespace vp
