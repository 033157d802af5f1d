#include "app/studio/recoverystore.h"

#include "core/formats/textio.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QStandardPaths>
#include <algorithm>

namespace bebal {

namespace {

const QString kManifest = QStringLiteral("manifest.json");
const QString kBehavioursFile = QStringLiteral("behaviours.xml");
const QString kVariablesFile = QStringLiteral("variables.var");
const QString kExperimentFile = QStringLiteral("experiment.exp");

std::optional<QString> writeFile(const QString& path, const QByteArray& bytes)
{
    if (auto saved = saveBytes(path, bytes); !saved)
        return saved.error();
    return std::nullopt;
}

std::optional<QString> readFile(const QString& path)
{
    QFile in(path);
    if (!in.open(QIODevice::ReadOnly))
        return std::nullopt;
    return QString::fromUtf8(in.readAll());
}

} // namespace

RecoveryStore::RecoveryStore(QString root) : m_root(std::move(root)) {}

QString RecoveryStore::defaultRoot()
{
    return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/recovery");
}

QString RecoveryStore::folderFor(const QString& project) const
{
    const QByteArray hash = QCryptographicHash::hash(QDir::cleanPath(project).toUtf8(), QCryptographicHash::Sha1).toHex().left(16);
    return QDir(m_root).filePath(QString::fromLatin1(hash));
}

std::optional<QString> RecoveryStore::write(const RecoverySet& set) const
{
    const QString folder = folderFor(set.project);
    if (!QDir().mkpath(folder))
        return tr("cannot create the recovery folder '%1'").arg(folder);
    QJsonObject files;
    const auto part = [&](const std::optional<QString>& text, const QString& key, const QString& name) -> std::optional<QString> {
        const QString path = QDir(folder).filePath(name);
        if (!text) {
            QFile::remove(path);
            return std::nullopt;
        }
        files.insert(key, name);
        return writeFile(path, text->toUtf8());
    };
    for (const auto& e : {part(set.behaviours, QStringLiteral("behaviours"), kBehavioursFile),
                          part(set.variables, QStringLiteral("variables"), kVariablesFile),
                          part(set.experiment, QStringLiteral("experiment"), kExperimentFile)})
        if (e)
            return e;
    QJsonArray poses;
    for (const ModelPose& p : set.poses)
        poses.append(QJsonObject{{QStringLiteral("name"), p.name}, {QStringLiteral("x"), p.x}, {QStringLiteral("y"), p.y},
                                 {QStringLiteral("heading"), p.heading}});
    const QJsonObject manifest{{QStringLiteral("format"), kFormatVersion},
                               {QStringLiteral("project"), QDir::cleanPath(set.project)},
                               {QStringLiteral("opened"), set.openedPath},
                               {QStringLiteral("written"), set.written.toUTC().toString(Qt::ISODateWithMs)},
                               {QStringLiteral("files"), files},
                               {QStringLiteral("poses"), poses}};
    return writeFile(QDir(folder).filePath(kManifest), QJsonDocument(manifest).toJson());
}

std::optional<RecoverySet> RecoveryStore::readFolder(const QString& folder) const
{
    const std::optional<QString> text = readFile(QDir(folder).filePath(kManifest));
    if (!text)
        return std::nullopt;
    QJsonParseError error;
    const QJsonDocument json = QJsonDocument::fromJson(text->toUtf8(), &error);
    if (error.error != QJsonParseError::NoError || !json.isObject())
        return std::nullopt;
    const QJsonObject m = json.object();
    if (m.value(QStringLiteral("format")).toInt() != kFormatVersion)
        return std::nullopt;
    RecoverySet set;
    set.folder = folder;
    set.project = m.value(QStringLiteral("project")).toString();
    set.openedPath = m.value(QStringLiteral("opened")).toString();
    set.written = QDateTime::fromString(m.value(QStringLiteral("written")).toString(), Qt::ISODateWithMs);
    if (set.project.isEmpty() || !set.written.isValid())
        return std::nullopt;
    const QJsonObject files = m.value(QStringLiteral("files")).toObject();
    const auto part = [&](const QString& key, std::optional<QString>* out) {
        if (!files.contains(key))
            return true;
        *out = readFile(QDir(folder).filePath(files.value(key).toString()));
        return out->has_value();
    };
    if (!part(QStringLiteral("behaviours"), &set.behaviours) || !part(QStringLiteral("variables"), &set.variables)
        || !part(QStringLiteral("experiment"), &set.experiment))
        return std::nullopt;
    for (const QJsonValue& v : m.value(QStringLiteral("poses")).toArray()) {
        const QJsonObject p = v.toObject();
        set.poses << ModelPose{p.value(QStringLiteral("name")).toString(), p.value(QStringLiteral("x")).toDouble(),
                               p.value(QStringLiteral("y")).toDouble(), p.value(QStringLiteral("heading")).toDouble()};
    }
    return set;
}

std::optional<RecoverySet> RecoveryStore::read(const QString& project) const
{
    std::optional<RecoverySet> set = readFolder(folderFor(project));
    // A hash collision must not hand one project another's changes.
    if (set && QDir::cleanPath(set->project) != QDir::cleanPath(project))
        return std::nullopt;
    return set;
}

QList<RecoverySet> RecoveryStore::all() const
{
    QList<RecoverySet> sets;
    const QDir root(m_root);
    for (const QString& name : root.entryList(QDir::Dirs | QDir::NoDotAndDotDot))
        if (std::optional<RecoverySet> set = readFolder(root.filePath(name)))
            sets << *set;
    std::sort(sets.begin(), sets.end(), [](const RecoverySet& a, const RecoverySet& b) { return a.written > b.written; });
    return sets;
}

bool RecoveryStore::remove(const QString& project) const
{
    QDir folder(folderFor(project));
    return folder.exists() && folder.removeRecursively();
}

} // namespace bebal
