#pragma once
// The scans and projects opened last, most recent first, for File → Open recent. Kept in a
// settings file (INI) when one is given, so the list survives a restart; otherwise (tests,
// --screenshot) only for the running window.

#include <QString>
#include <QStringList>
#include <memory>

class QSettings;

namespace vp {

class RecentFiles {
  public:
    static constexpr int kMaxFiles = 10;

    RecentFiles();
    ~RecentFiles();

    /// Reads the list from `settingsFile` (INI) and keeps it there from now on.
    void setSettingsFile(const QString& settingsFile);
    QStringList files() const { return files_; }
    /// Puts the file (made absolute) first, dropping an older entry and the oldest beyond 10.
    void add(const QString& path);
    void remove(const QString& path);

  private:
    void store();

    std::unique_ptr<QSettings> settings_;
    QStringList files_;
};

}  // namespace vp
