// Lexer and recursive-descent parser of OpenFOAM-syntax dictionaries.
#include "io/dictionary/DictionaryParser.hpp"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <iterator>
#include <optional>
#include <sstream>
#include <system_error>

#include "core/Error.hpp"

namespace mlpgr::io {

namespace fs = std::filesystem;

enum class TokenKind {
  End,
  Word,
  Number,
  String,
  Variable,
  Directive,
  LBrace,
  RBrace,
  LParen,
  RParen,
  Semicolon
};

/// One lexical token: its kind, text (variable name without '$', directive with '#'), number
/// value and where it starts; endLine is the line it ends on (strings may span lines).
struct DictToken {
  TokenKind kind = TokenKind::End;
  std::string text;
  double number = 0.0;
  SourcePosition pos;
  int endLine = 0;
};

namespace {

bool isWordChar(char ch) {
  const auto c = static_cast<unsigned char>(ch);
  if (c <= 0x20 || c == 0x7f) return false;
  return c != '"' && c != ';' && c != '{' && c != '}' && c != '(' && c != ')';
}

/// A whole number as OpenFOAM writes them: 1, -2.5E+3, .5, 1e-5 (no hex, inf or nan).
bool parseNumber(std::string_view chunk, double& value) {
  bool digit = false;
  for (char c : chunk) {
    if (c >= '0' && c <= '9') {
      digit = true;
    } else if (c != '.' && c != 'e' && c != 'E' && c != '+' && c != '-') {
      return false;
    }
  }
  if (!digit || chunk.front() == 'e' || chunk.front() == 'E') return false;
  if (chunk.front() == '+') {
    chunk.remove_prefix(1);
    if (chunk.empty() || chunk.front() == '+' || chunk.front() == '-') return false;
  }
  const char* end = chunk.data() + chunk.size();
  auto result = std::from_chars(chunk.data(), end, value, std::chars_format::general);
  return result.ec == std::errc{} && result.ptr == end;
}

std::string describe(const DictToken& t) {
  switch (t.kind) {
    case TokenKind::End: return "end of file";
    case TokenKind::String: return "string \"" + t.text + "\"";
    case TokenKind::Variable: return "'$" + t.text + "'";
    default: return "'" + t.text + "'";
  }
}

bool readFile(const fs::path& path, std::string& out) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return false;
  const auto size = fs::file_size(path, ec);
  if (ec || size > DictionaryParser::maxFileBytes) return false;
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream buffer;
  buffer << in.rdbuf();
  out = buffer.str();
  return !in.bad();
}

fs::path canonicalOf(const fs::path& path) {
  std::error_code ec;
  fs::path c = fs::weakly_canonical(path, ec);
  return ec ? path.lexically_normal() : c;
}

}  // namespace

/// Splits dictionary text into tokens, skipping white space and comments; one token of lookahead.
class DictLexer {
 public:
  DictLexer(std::string_view text, std::string file) : text_(text), file_(std::move(file)) {}

  const std::string& file() const { return file_; }
  const DictToken& peek() {
    if (!peeked_) peeked_ = lex();
    return *peeked_;
  }
  DictToken next() {
    DictToken t = peeked_ ? std::move(*peeked_) : lex();
    peeked_.reset();
    previousLine_ = t.endLine;
    return t;
  }
  /// Line on which the token last returned by next() ended.
  int previousLine() const { return previousLine_; }

 private:
  DictToken lex();
  void skipSpaceAndComments();
  std::size_t scanWord(std::size_t start) const;
  std::size_t matchParentheses(std::size_t open) const;
  void lexString(DictToken& t);
  [[noreturn]] void fail(int line, const std::string& message) const {
    throw DictionaryParseError({file_, line}, message);
  }

  std::string_view text_;
  std::string file_;
  std::size_t pos_ = 0;
  int line_ = 1;
  int previousLine_ = 1;
  std::optional<DictToken> peeked_;
};

void DictLexer::skipSpaceAndComments() {
  while (pos_ < text_.size()) {
    const char c = text_[pos_];
    const char after = pos_ + 1 < text_.size() ? text_[pos_ + 1] : '\0';
    if (c == '\n') {
      ++line_;
      ++pos_;
    } else if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
      ++pos_;
    } else if (c == '/' && after == '/') {
      while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
    } else if (c == '/' && after == '*') {
      const int startLine = line_;
      const std::size_t close = text_.find("*/", pos_ + 2);
      if (close == std::string_view::npos) fail(startLine, "unterminated comment: '/*' without '*/'");
      line_ += static_cast<int>(std::count(text_.begin() + static_cast<std::ptrdiff_t>(pos_),
                                           text_.begin() + static_cast<std::ptrdiff_t>(close), '\n'));
      pos_ = close + 2;
    } else {
      return;
    }
  }
}

// The closing ')' of a parenthesis inside a word such as div(phi,U), or npos when the parentheses
// do not close before a character that cannot be part of a word.
std::size_t DictLexer::matchParentheses(std::size_t open) const {
  int depth = 0;
  for (std::size_t q = open; q < text_.size(); ++q) {
    const char c = text_[q];
    if (c == '(') {
      ++depth;
    } else if (c == ')') {
      if (--depth == 0) return q;
    } else if (!isWordChar(c) ||
               (c == '/' && q + 1 < text_.size() && (text_[q + 1] == '/' || text_[q + 1] == '*'))) {
      return std::string_view::npos;
    }
  }
  return std::string_view::npos;
}

std::size_t DictLexer::scanWord(std::size_t start) const {
  std::size_t p = start;
  while (p < text_.size()) {
    const char c = text_[p];
    if (c == '/' && p + 1 < text_.size() && (text_[p + 1] == '/' || text_[p + 1] == '*')) break;
    if (c == '(' && p > start) {
      const std::size_t close = matchParentheses(p);
      if (close == std::string_view::npos) break;
      p = close + 1;
      continue;
    }
    if (!isWordChar(c)) break;
    ++p;
  }
  return p;
}

void DictLexer::lexString(DictToken& t) {
  t.kind = TokenKind::String;
  ++pos_;
  for (;;) {
    if (pos_ >= text_.size()) fail(t.pos.line, "unterminated string: no closing '\"'");
    const char c = text_[pos_++];
    if (c == '"') return;
    if (c == '\n') ++line_;
    if (c != '\\') {
      t.text += c;
      continue;
    }
    if (pos_ >= text_.size()) fail(t.pos.line, "unterminated string: no closing '\"'");
    const char e = text_[pos_++];
    switch (e) {
      case '"': t.text += '"'; break;
      case '\\': t.text += '\\'; break;
      case 'n': t.text += '\n'; break;
      case 't': t.text += '\t'; break;
      case '\n': ++line_; break;  // line continuation
      default: t.text += '\\'; t.text += e;
    }
  }
}

DictToken DictLexer::lex() {
  skipSpaceAndComments();
  DictToken t;
  t.pos = {file_, line_};
  if (pos_ >= text_.size()) {
    t.endLine = line_;
    return t;
  }
  const char c = text_[pos_];
  const auto single = [&](TokenKind kind) {
    t.kind = kind;
    t.text = std::string(1, c);
    ++pos_;
  };
  switch (c) {
    case '{': single(TokenKind::LBrace); break;
    case '}': single(TokenKind::RBrace); break;
    case '(': single(TokenKind::LParen); break;
    case ')': single(TokenKind::RParen); break;
    case ';': single(TokenKind::Semicolon); break;
    case '"': lexString(t); break;
    case '$': {
      t.kind = TokenKind::Variable;
      std::size_t end = 0;
      if (pos_ + 1 < text_.size() && text_[pos_ + 1] == '{') {
        end = text_.find('}', pos_ + 2);
        if (end == std::string_view::npos) fail(line_, "unterminated variable name: '${' without '}'");
        t.text = std::string(text_.substr(pos_ + 2, end - pos_ - 2));
        ++end;
      } else {
        end = scanWord(pos_ + 1);
        t.text = std::string(text_.substr(pos_ + 1, end - pos_ - 1));
      }
      if (t.text.empty() || t.text.find('\n') != std::string::npos)
        fail(line_, "expected a variable name after '$'");
      pos_ = end;
      break;
    }
    case '#': {
      t.kind = TokenKind::Directive;
      const std::size_t end = scanWord(pos_ + 1);
      t.text = std::string(text_.substr(pos_, end - pos_));
      pos_ = end;
      break;
    }
    default: {
      if (!isWordChar(c)) {
        fail(line_,
             "unexpected character (byte value " + std::to_string(static_cast<unsigned char>(c)) + ")");
      }
      const std::size_t end = scanWord(pos_);
      t.text = std::string(text_.substr(pos_, end - pos_));
      t.kind = parseNumber(t.text, t.number) ? TokenKind::Number : TokenKind::Word;
      pos_ = end;
    }
  }
  t.endLine = line_;
  return t;
}

// ---------------------------------------------------------------------------------------------
// Parser

Dictionary DictionaryParser::parseFile(const fs::path& path) {
  std::string text;
  if (!readFile(path, text)) throw IoError("cannot read dictionary file '" + path.string() + "'");
  DictionaryParser parser;
  parser.includeStack_.push_back(canonicalOf(path));
  parser.includeNames_.push_back(path.string());
  Dictionary dict(path.filename().string(), {path.string(), 1});
  parser.scopes_.push_back(&dict);
  DictLexer lexer(text, path.string());
  parser.parseEntries(lexer, dict, Level::MainTop, nullptr);
  return dict;
}

Dictionary DictionaryParser::parseString(std::string_view text, const std::string& fileName) {
  DictionaryParser parser;
  Dictionary dict(fs::path(fileName).filename().string(), {fileName, 1});
  parser.scopes_.push_back(&dict);
  DictLexer lexer(text, fileName);
  parser.parseEntries(lexer, dict, Level::MainTop, nullptr);
  return dict;
}

std::vector<Value> DictionaryParser::parseValue(std::string_view text, const std::string& fileName) {
  DictionaryParser parser;
  DictLexer lexer(text, fileName);
  std::vector<Value> out;
  for (DictToken t = lexer.next(); t.kind != TokenKind::End; t = lexer.next()) {
    if (t.kind == TokenKind::LBrace) {
      out.push_back(parser.parseDictValue(lexer, t, "", t.pos));
    } else {
      parser.parseValueTokens(lexer, t, out);
    }
  }
  return out;
}

void DictionaryParser::enter(const SourcePosition& pos) {
  if (++depth_ > maxDepth) {
    throw DictionaryParseError(pos,
                               "nesting deeper than " + std::to_string(maxDepth) + " levels of '{' and '('");
  }
}

void DictionaryParser::parseEntries(DictLexer& lexer, Dictionary& dict, Level level,
                                    const SourcePosition* openedAt) {
  for (;;) {
    DictToken t = lexer.next();
    switch (t.kind) {
      case TokenKind::End:
        if (level == Level::Nested) {
          const std::string name = dict.name().empty() ? "" : " '" + dict.name() + "'";
          throw DictionaryParseError(
              *openedAt, "unterminated dictionary" + name + ": no closing '}' before end of file");
        }
        return;
      case TokenKind::RBrace:
        if (level == Level::Nested) return;
        throw DictionaryParseError(t.pos, "stray '}' with no matching '{'");
      case TokenKind::Semicolon: break;
      case TokenKind::Directive: directive(lexer, t, dict); break;
      case TokenKind::Variable: mergeVariable(lexer, t, dict, level); break;
      case TokenKind::Word:
      case TokenKind::Number:
      case TokenKind::String: parseEntry(lexer, dict, level, t); break;
      default:
        throw DictionaryParseError(t.pos, "unexpected " + describe(t) + " where a keyword was expected");
    }
  }
}

void DictionaryParser::parseEntry(DictLexer& lexer, Dictionary& dict, Level level,
                                  const DictToken& keyToken) {
  Entry entry{keyToken.text, keyToken.pos, {}, false};
  if (lexer.peek().kind == TokenKind::LBrace) {
    const DictToken open = lexer.next();
    entry.tokens.push_back(parseDictValue(lexer, open, keyToken.text, keyToken.pos));
    addEntry(dict, std::move(entry), level);
    return;
  }
  std::vector<int> endLines;  // line on which each value token ended, for "missing ';'" messages
  const auto missingSemicolon = [&](int line) {
    return DictionaryParseError({keyToken.pos.file, line}, "missing ';' after entry '" + keyToken.text + "'");
  };
  for (;;) {
    const DictToken t = lexer.next();
    if (t.kind == TokenKind::Semicolon) break;
    if (t.kind == TokenKind::End || t.kind == TokenKind::RBrace) {
      throw missingSemicolon(endLines.empty() ? keyToken.pos.line : endLines.back());
    }
    if (t.kind == TokenKind::LBrace) {
      throw missingSemicolon(endLines.size() >= 2 ? endLines[endLines.size() - 2] : keyToken.pos.line);
    }
    if (t.kind == TokenKind::Directive) {
      throw DictionaryParseError(
          t.pos,
          "directive '" + t.text + "' is not allowed inside the value of entry '" + keyToken.text + "'");
    }
    parseValueTokens(lexer, t, entry.tokens);
    endLines.push_back(lexer.previousLine());
  }
  if (entry.tokens.size() > 1) {
    for (const Value& v : entry.tokens) {
      if (v.isDict()) {
        throw DictionaryParseError(keyToken.pos, "entry '" + keyToken.text +
                                                     "' mixes a dictionary with other values; a dictionary "
                                                     "variable must stand alone, as in 'key $dict;'");
      }
    }
  }
  if (entry.isDict()) entry.tokens.front().asDict().name_ = entry.key;
  addEntry(dict, std::move(entry), level);
}

void DictionaryParser::parseValueTokens(DictLexer& lexer, const DictToken& t, std::vector<Value>& out) {
  switch (t.kind) {
    case TokenKind::Number: out.push_back(Value::number(t.number, t.text, t.pos)); return;
    case TokenKind::Word: out.push_back(Value::word(t.text, t.pos)); return;
    case TokenKind::String: out.push_back(Value::string(t.text, t.pos)); return;
    case TokenKind::LParen: out.push_back(parseList(lexer, t)); return;
    case TokenKind::Variable: {
      std::vector<Value> copies = copyForSplice(resolve(t), t);
      std::move(copies.begin(), copies.end(), std::back_inserter(out));
      return;
    }
    default: throw DictionaryParseError(t.pos, "unexpected " + describe(t));
  }
}

Value DictionaryParser::parseList(DictLexer& lexer, const DictToken& open) {
  enter(open.pos);
  std::vector<Value> items;
  const std::string where =
      " inside the list opened at line " + std::to_string(open.pos.line) + " (missing ')'?)";
  for (;;) {
    const DictToken t = lexer.next();
    switch (t.kind) {
      case TokenKind::RParen: leave(); return Value::list(std::move(items), open.pos);
      case TokenKind::End:
        throw DictionaryParseError(open.pos, "unterminated list: no closing ')' before end of file");
      case TokenKind::Semicolon:
      case TokenKind::RBrace: throw DictionaryParseError(t.pos, "unexpected '" + t.text + "'" + where);
      case TokenKind::Directive:
        throw DictionaryParseError(t.pos, "directive '" + t.text + "' is not allowed inside a list");
      case TokenKind::LBrace: {
        // `name { ... }` inside a list is a named dictionary: the name stays a Word item before it.
        const std::string name = !items.empty() && items.back().isWord() ? items.back().text() : "";
        items.push_back(parseDictValue(lexer, t, name, t.pos));
        break;
      }
      default: parseValueTokens(lexer, t, items);
    }
  }
}

Value DictionaryParser::parseDictValue(DictLexer& lexer, const DictToken& open, const std::string& name,
                                       const SourcePosition& pos) {
  enter(open.pos);
  auto dict = std::make_shared<Dictionary>(name, pos);
  scopes_.push_back(dict.get());
  parseEntries(lexer, *dict, Level::Nested, &open.pos);
  scopes_.pop_back();
  leave();
  return Value::dict(std::move(dict), open.pos);
}

void DictionaryParser::addEntry(Dictionary& dict, Entry entry, Level level) {
  const bool header = entry.key == "FoamFile" && entry.isDict();
  if (header && level == Level::MainTop) {
    dict.header_ = std::make_shared<Dictionary>(std::move(entry.tokens.front().asDict()));
    dict.header_->name_ = "FoamFile";
  } else if (!(header && level == Level::IncludedTop)) {  // headers of included files are dropped
    dict.set(std::move(entry));
  }
}

void DictionaryParser::directive(DictLexer& lexer, const DictToken& t, Dictionary& dict) {
  if (t.text == "#include") {
    include(lexer, t, dict, false);
  } else if (t.text == "#includeIfPresent") {
    include(lexer, t, dict, true);
  } else if (t.text == "#inputMode") {
    throw DictionaryParseError(t.pos,
                               "directive '#inputMode' is not supported: a later duplicate key always "
                               "replaces the earlier one");
  } else {
    throw DictionaryParseError(t.pos,
                               "unknown directive '" + t.text + "' (supported: #include, #includeIfPresent)");
  }
}

void DictionaryParser::include(DictLexer& lexer, const DictToken& t, Dictionary& dict, bool optional) {
  const DictToken name = lexer.next();
  if (name.kind != TokenKind::String && name.kind != TokenKind::Word) {
    throw DictionaryParseError(t.pos, "expected a file name in quotes after '" + t.text + "'");
  }
  const fs::path given(name.text);
  const fs::path target =
      given.is_absolute() ? given : (fs::path(lexer.file()).parent_path() / given).lexically_normal();
  const std::string shown = target.string();
  const fs::path canonical = canonicalOf(target);
  const auto cycle = std::find(includeStack_.begin(), includeStack_.end(), canonical);
  if (cycle != includeStack_.end()) {
    std::string chain;
    for (auto i = static_cast<std::size_t>(cycle - includeStack_.begin()); i < includeNames_.size(); ++i) {
      chain += includeNames_[i] + " -> ";
    }
    throw DictionaryParseError(t.pos, "include cycle: " + chain + shown);
  }
  if (includeStack_.size() >= static_cast<std::size_t>(maxIncludeDepth)) {
    throw DictionaryParseError(t.pos,
                               "#include nested deeper than " + std::to_string(maxIncludeDepth) + " files");
  }
  std::string text;
  if (!readFile(target, text)) {
    if (optional) return;
    throw DictionaryParseError(t.pos,
                               "cannot open included file '" + name.text + "' (looked for " + shown + ")");
  }
  includeStack_.push_back(canonical);
  includeNames_.push_back(shown);
  DictLexer included(text, shown);
  parseEntries(included, dict, Level::IncludedTop, nullptr);
  includeStack_.pop_back();
  includeNames_.pop_back();
}

void DictionaryParser::mergeVariable(DictLexer& lexer, const DictToken& t, Dictionary& dict, Level level) {
  const Entry& source = resolve(t);
  if (!source.isDict()) {
    throw DictionaryParseError(t.pos, "'$" + t.text +
                                          "' used as an entry must name a dictionary, but its value is '" +
                                          source.valueString() + "'");
  }
  std::vector<Value> copy = copyForSplice(source, t);
  for (const Entry& e : copy.front().asDict().entries()) addEntry(dict, e, level);
  if (lexer.peek().kind == TokenKind::Semicolon) lexer.next();
}

const Entry& DictionaryParser::resolve(const DictToken& variable) const {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (;;) {
    const std::size_t slash = variable.text.find('/', start);
    parts.push_back(
        variable.text.substr(start, slash == std::string::npos ? std::string::npos : slash - start));
    if (slash == std::string::npos) break;
    start = slash + 1;
  }
  const auto undefined = [&] {
    return DictionaryParseError(variable.pos, "undefined variable '$" + variable.text + "'");
  };
  auto scope = static_cast<std::ptrdiff_t>(scopes_.size()) - 1;
  std::size_t i = 0;
  if (parts.size() > 1 && parts[0].empty()) {  // $/a/b: from the top-level dictionary
    scope = 0;
    i = 1;
  }
  for (; i < parts.size() && parts[i] == ".."; ++i) --scope;
  if (scope < 0 || i == parts.size()) throw undefined();
  const Entry* entry = nullptr;
  for (auto s = scope; s >= 0 && entry == nullptr; --s)
    entry = scopes_[static_cast<std::size_t>(s)]->findEntry(parts[i]);
  for (++i; entry != nullptr && i < parts.size(); ++i) {
    entry = entry->isDict() ? entry->tokens.front().asDict().findEntry(parts[i]) : nullptr;
  }
  if (entry == nullptr) throw undefined();
  return *entry;
}

namespace {
void markUsed(const Value& v) {
  if (v.isDict()) {
    v.asDict().markAllUsed();
  } else if (v.isList()) {
    for (const Value& item : v.items()) markUsed(item);
  }
}
}  // namespace

std::vector<Value> DictionaryParser::copyForSplice(const Entry& source, const DictToken& variable) {
  std::size_t count = 0;
  int depth = 0;
  for (const Value& v : source.tokens) {
    count += v.nodeCount();
    depth = std::max(depth, v.depth());
  }
  if (depth_ + depth > maxDepth) {
    throw DictionaryParseError(variable.pos, "substituting '$" + variable.text + "' nests deeper than " +
                                                 std::to_string(maxDepth) + " levels of '{' and '('");
  }
  splicedValues_ += count;
  if (splicedValues_ > maxSplicedValues) {
    throw DictionaryParseError(variable.pos, "substituting '$" + variable.text +
                                                 "' makes the dictionary too large (over " +
                                                 std::to_string(maxSplicedValues) + " copied values)");
  }
  // Read through a variable counts as use, so template dictionaries are not reported as unused.
  source.used = true;
  std::vector<Value> out;
  out.reserve(source.tokens.size());
  for (const Value& v : source.tokens) {
    markUsed(v);
    out.push_back(v.deepCopy());
  }
  return out;
}

}  // namespace mlpgr::io
