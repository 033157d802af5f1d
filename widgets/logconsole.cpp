#include "widgets/logconsole.h"

#include <QComboBox>
#include <QFontDatabase>
#include <QHBoxLayout>
#include <QLabel>
#include <QPlainTextEdit>
#include <QScrollBar>
#include <QTextBlock>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>

namespace bebal {

namespace {

struct LevelStyle {
    const char* name;
    const char* colour;
};

LevelStyle styleOf(QtMsgType level)
{
    switch (level) {
    case QtDebugMsg:
        return {QT_TRANSLATE_NOOP("bebal::LogConsole", "debug"), "#7a7a7a"};
    case QtInfoMsg:
        return {QT_TRANSLATE_NOOP("bebal::LogConsole", "info"), "#1f5fa8"};
    case QtWarningMsg:
        return {QT_TRANSLATE_NOOP("bebal::LogConsole", "warning"), "#a86400"};
    case QtCriticalMsg:
    case QtFatalMsg:
        return {QT_TRANSLATE_NOOP("bebal::LogConsole", "error"), "#c0262d"};
    }
    return {QT_TRANSLATE_NOOP("bebal::LogConsole", "info"), "#1f5fa8"};
}

} // namespace

LogConsole::LogConsole(QWidget* parent) : QWidget(parent)
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(2);
    auto* bar = new QHBoxLayout;
    bar->setContentsMargins(4, 2, 4, 0);
    m_filter = new QComboBox(this);
    m_filter->addItem(tr("Everything"), static_cast<int>(QtDebugMsg));
    m_filter->addItem(tr("Info and above"), static_cast<int>(QtInfoMsg));
    m_filter->addItem(tr("Warnings and errors"), static_cast<int>(QtWarningMsg));
    m_filter->addItem(tr("Errors only"), static_cast<int>(QtCriticalMsg));
    m_filter->setCurrentIndex(1);
    m_filter->setToolTip(tr("Lowest level shown"));
    auto* clearButton = new QToolButton(this);
    clearButton->setText(tr("Clear"));
    clearButton->setToolTip(tr("Forget every entry"));
    bar->addWidget(new QLabel(tr("Show:"), this));
    bar->addWidget(m_filter);
    bar->addStretch(1);
    bar->addWidget(clearButton);
    layout->addLayout(bar);
    m_text = new QPlainTextEdit(this);
    m_text->setReadOnly(true);
    m_text->setUndoRedoEnabled(false);
    m_text->setLineWrapMode(QPlainTextEdit::WidgetWidth);
    m_text->setMaximumBlockCount(kMaxEntries);
    m_text->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
    layout->addWidget(m_text, 1);
    connect(m_filter, &QComboBox::currentIndexChanged, this,
            [this](int i) { setMinimumLevel(static_cast<QtMsgType>(m_filter->itemData(i).toInt())); });
    connect(clearButton, &QToolButton::clicked, this, &LogConsole::clear);
}

int LogConsole::rank(QtMsgType level)
{
    switch (level) {
    case QtDebugMsg:
        return 0;
    case QtInfoMsg:
        return 1;
    case QtWarningMsg:
        return 2;
    case QtCriticalMsg:
    case QtFatalMsg:
        return 3;
    }
    return 1;
}

int LogConsole::count(QtMsgType level) const
{
    return static_cast<int>(std::count_if(m_entries.begin(), m_entries.end(), [&](const Entry& e) { return rank(e.level) == rank(level); }));
}

QString LogConsole::visibleText() const
{
    return m_text->toPlainText();
}

void LogConsole::append(QtMsgType level, const QString& text)
{
    m_entries.append(Entry{QDateTime::currentDateTime(), level, text});
    if (m_entries.size() > kMaxEntries)
        m_entries.removeFirst();
    if (visible(m_entries.back()))
        show(m_entries.back());
}

void LogConsole::appendDiagnostics(const Diagnostics& diagnostics)
{
    for (const Diagnostic& d : diagnostics) {
        const QtMsgType level = d.severity == Diagnostic::Severity::Error ? QtCriticalMsg
                                : d.severity == Diagnostic::Severity::Warning ? QtWarningMsg
                                                                              : QtInfoMsg;
        append(level, d.toString());
    }
}

void LogConsole::setMinimumLevel(QtMsgType level)
{
    if (rank(level) == rank(m_minimum))
        return;
    m_minimum = level;
    const int item = m_filter->findData(static_cast<int>(level));
    if (item >= 0 && item != m_filter->currentIndex())
        m_filter->setCurrentIndex(item);
    refill();
}

void LogConsole::clear()
{
    m_entries.clear();
    m_text->clear();
}

void LogConsole::show(const Entry& e)
{
    const LevelStyle style = styleOf(e.level);
    const QString html = QStringLiteral("<span style=\"color:#8a8a8a\">%1</span>&nbsp;&nbsp;"
                                        "<span style=\"color:%2;font-weight:600\">%3</span>&nbsp;&nbsp;%4")
                             .arg(e.time.toString(QStringLiteral("HH:mm:ss")), QLatin1String(style.colour),
                                  tr(style.name).leftJustified(7, u' ').replace(u' ', QStringLiteral("&nbsp;")),
                                  e.text.toHtmlEscaped().replace(u'\n', QStringLiteral("<br>")));
    QScrollBar* bar = m_text->verticalScrollBar();
    const bool atEnd = bar->value() >= bar->maximum() - 2;
    m_text->appendHtml(html);
    if (atEnd)
        bar->setValue(bar->maximum());
}

void LogConsole::refill()
{
    m_text->clear();
    for (const Entry& e : m_entries)
        if (visible(e))
            show(e);
}

} // namespace bebal
