#include "recent_files.h"

#include <QFileInfo>
#include <QSettings>

namespace vp {

namespace {

const char* const kKey = "recentFiles";

}  // namespace

RecentFiles::RecentFiles() = default;
RecentFiles::~RecentFiles() = default;

void RecentFiles::setSettingsFile(const QString& settingsFile) {
    settings_ = std::make_unique<QSettings>(settingsFile, QSettings::IniFormat);
    files_ = settings_->value(kKey).toStringList().mid(0, kMaxFiles);
}

void RecentFiles::add(const QString& path) {
    const QString absolute = QFileInfo(path).absoluteFilePath();
    files_.removeAll(absolute);
    files_.prepend(absolute);
    while (files_.size() > kMaxFiles) files_.removeLast();
    store();
}

void RecentFiles::remove(const QString& path) {
    if (files_.removeAll(QFileInfo(path).absoluteFilePath()) > 0) store();
}

void RecentFiles::store() {
    if (!settings_) return;
    settings_->setValue(kKey, files_);
    settings_->sync();
}

}  // namespace vp
