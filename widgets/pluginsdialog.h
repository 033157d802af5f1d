#pragma once

#include "core/formats/diagnostic.h"

#include <QDialog>
#include <QStringList>

class QLabel;
class QListWidget;
class QPushButton;

namespace bebal {

/// Preferences ▸ Plugins: the plugin files the studio loads at start-up (kept in QSettings by
/// the caller), with Add… and Remove. Each row says whether the file is loaded now, and if it
/// failed, why. The registry is filled once, before any window exists, so a change takes effect
/// when the studio starts again (the dialog says so).
class PluginsDialog : public QDialog {
    Q_OBJECT
public:
    /// `files`: the list as saved; `loaded`: the canonical paths of the plugins loaded now (the
    /// saved ones, BEBAL_PLUGIN_PATH's, --plugin's); `errors`: the loader's errors (their
    /// `file` or message names the plugin).
    PluginsDialog(QStringList files, QStringList loaded, Diagnostics errors, QWidget* parent = nullptr);

    /// The list as edited.
    [[nodiscard]] QStringList files() const { return m_files; }
    /// Adds a file as the Add… button does after its file dialog (for tests).
    void addFile(const QString& path);
    /// Removes the selected row (the Remove button).
    void removeSelected();
    /// Row `i`'s text (for tests).
    [[nodiscard]] QString rowText(int i) const;
    [[nodiscard]] int rowCount() const;

    /// The QSettings key of the list (a QStringList).
    static constexpr const char* kSettingsKey = "plugins/files";

private:
    void rebuild();
    [[nodiscard]] QString status(const QString& file) const;

    QStringList m_files;
    QStringList m_loaded;
    Diagnostics m_errors;
    QListWidget* m_list = nullptr;
    QPushButton* m_remove = nullptr;
};

} // namespace bebal
