#include "autosave.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <functional>
#include <string_view>

#include "mesh/errors.h"
#include "mesh/mesh_io.h"
#include "user_messages.h"

namespace vp {

namespace {

const char* const kAutosaveName = "autosave.vprep";
const char* const kScanCopyBase = "autosave-scan.";

}  // namespace

Autosave::Autosave(std::function<std::optional<DesignProject>()> snapshot, QObject* parent)
    : QObject(parent), snapshot_(std::move(snapshot)) {
    timer_.setSingleShot(true);
    timer_.setInterval(30000);
    connect(&timer_, &QTimer::timeout, this, &Autosave::write);
}

void Autosave::setDirectory(const QString& directory) {
    timer_.stop();
    directory_ = directory;
    scanCopyHash_ = 0;
}

QString Autosave::path() const {
    return directory_.isEmpty() ? QString() : QDir(directory_).filePath(kAutosaveName);
}

void Autosave::changed() {
    if (!directory_.isEmpty() && !timer_.isActive()) timer_.start();
}

void Autosave::committed() {
    timer_.stop();
    write();
}

void Autosave::discard() {
    timer_.stop();
    if (directory_.isEmpty()) return;
    const QDir dir(directory_);
    QFile::remove(dir.filePath(kAutosaveName));
    for (const QString& copy : dir.entryList({QString(kScanCopyBase) + "*"}, QDir::Files))
        QFile::remove(dir.filePath(copy));
    scanCopyHash_ = 0;
}

void Autosave::write() {
    if (directory_.isEmpty()) return;
    std::optional<DesignProject> project = snapshot_();
    if (!project) return;
    try {
        if (!QDir().mkpath(directory_))
            throw IoError(directory_.toStdString(), "cannot create the autosave folder");
        if (project->scanPath.empty()) {
            // Written once per scan, not with every edit: a dense scan is tens of MB.
            const QString copy =
                QDir(directory_)
                    .filePath(kScanCopyBase +
                              QFileInfo(QString::fromStdString(project->scanName)).suffix());
            const size_t hash = std::hash<std::string_view>()(project->embeddedScan);
            if (hash != scanCopyHash_ || !QFileInfo::exists(copy)) {
                writeFileAtomically(copy.toStdString(), project->embeddedScan);
                scanCopyHash_ = hash;
            }
            project->scanPath = copy.toStdString();
            project->embeddedScan.clear();
        }
        writeProject(path().toStdString(), *project, false);
    } catch (const std::exception& e) {
        emit failed(userMessage(e));
    }
}

}  // namespace vp
