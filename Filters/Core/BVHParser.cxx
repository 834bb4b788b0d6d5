// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "BVHParser.h"

#include <algorithm>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <string_view>
#include <unordered_map>
#include <unordered_set>
#include <utility>

#if !defined(__cpp_lib_to_chars)
#include <locale>
#include <sstream>
#endif

namespace armature
{

namespace
{

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;

bool IsBlank(char c)
{
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
}

bool IsDigit(char c)
{
  return c >= '0' && c <= '9';
}

// A token for an error message: printable ASCII, at most 40 characters.
std::string Quote(std::string_view s)
{
  static const char hex[] = "0123456789abcdef";
  std::string r = "'";
  const std::size_t n = std::min<std::size_t>(s.size(), 40);
  for (std::size_t i = 0; i < n; ++i)
  {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c >= 0x20 && c < 0x7f)
    {
      r += static_cast<char>(c);
    }
    else
    {
      r += "\\x";
      r += hex[c >> 4];
      r += hex[c & 15];
    }
  }
  if (s.size() > n)
  {
    r += "...";
  }
  r += "'";
  return r;
}

// Strict decimal number: [+-]? (d+ ('.' d*)? | '.' d+) ([eE] [+-]? d+)?, the whole token.
bool ParseNumber(std::string_view s, double& value)
{
  const char* p = s.data();
  const char* const end = p + s.size();
  const char* q = p;
  if (q != end && (*q == '+' || *q == '-'))
  {
    ++q;
  }
  const char* digits = q;
  while (q != end && IsDigit(*q))
  {
    ++q;
  }
  std::size_t mantissaDigits = static_cast<std::size_t>(q - digits);
  if (q != end && *q == '.')
  {
    ++q;
    const char* frac = q;
    while (q != end && IsDigit(*q))
    {
      ++q;
    }
    mantissaDigits += static_cast<std::size_t>(q - frac);
  }
  if (mantissaDigits == 0)
  {
    return false;
  }
  if (q != end && (*q == 'e' || *q == 'E'))
  {
    ++q;
    if (q != end && (*q == '+' || *q == '-'))
    {
      ++q;
    }
    const char* exp = q;
    while (q != end && IsDigit(*q))
    {
      ++q;
    }
    if (q == exp)
    {
      return false;
    }
  }
  if (q != end)
  {
    return false;
  }
  // from_chars accepts no leading '+'.
  const char* first = (*p == '+') ? p + 1 : p;
#if defined(__cpp_lib_to_chars)
  double v = 0.0;
  const auto res = std::from_chars(first, end, v, std::chars_format::general);
  if (res.ec != std::errc() || res.ptr != end)
  {
    return false; // out of range
  }
#else
  // Fallback for standard libraries without floating-point from_chars: the classic locale.
  std::istringstream in(std::string(first, end));
  in.imbue(std::locale::classic());
  double v = 0.0;
  in >> v;
  if (in.fail())
  {
    return false;
  }
#endif
  if (!std::isfinite(v))
  {
    return false;
  }
  value = v;
  return true;
}

// Digits only, value <= limit.
bool ParseCount(std::string_view s, long long limit, long long& value)
{
  if (s.empty())
  {
    return false;
  }
  long long v = 0;
  for (const char c : s)
  {
    if (!IsDigit(c))
    {
      return false;
    }
    v = v * 10 + (c - '0');
    if (v > limit)
    {
      value = limit + 1; // too large
      return true;
    }
  }
  value = v;
  return true;
}

bool ChannelFromName(std::string_view s, BVHChannel& c)
{
  static const char* const names[6] = {
    "Xposition", "Yposition", "Zposition", "Xrotation", "Yrotation", "Zrotation"
  };
  for (int i = 0; i < 6; ++i)
  {
    if (s == names[i])
    {
      c = static_cast<BVHChannel>(i);
      return true;
    }
  }
  return false;
}

class Lexer
{
public:
  Lexer(const char* text, std::size_t size)
    : P(text)
    , End(text + size)
  {
    // UTF-8 byte order mark.
    if (size >= 3 && static_cast<unsigned char>(text[0]) == 0xEF &&
      static_cast<unsigned char>(text[1]) == 0xBB && static_cast<unsigned char>(text[2]) == 0xBF)
    {
      this->P += 3;
    }
  }

  /// Skips blanks, counting lines; returns false at the end of the input.
  bool SkipBlanks()
  {
    const char* p = this->P;
    const char* const end = this->End;
    while (p != end && IsBlank(*p))
    {
      if (*p == '\n' || (*p == '\r' && (p + 1 == end || p[1] != '\n')))
      {
        ++this->Line;
      }
      ++p;
    }
    this->P = p;
    return p != end;
  }

  /// The next token (a maximal run of non-blank bytes); false at the end.
  bool Next(std::string_view& token)
  {
    if (!this->SkipBlanks())
    {
      token = std::string_view();
      return false;
    }
    this->TokenLine = this->Line;
    const char* start = this->P;
    const char* p = start;
    while (p != this->End && !IsBlank(*p))
    {
      ++p;
    }
    this->P = p;
    token = std::string_view(start, static_cast<std::size_t>(p - start));
    return true;
  }

  /// The rest of the current line without its surrounding blanks; consumes it (not the
  /// line break).
  std::string_view RestOfLine()
  {
    const char* p = this->P;
    while (p != this->End && (*p == ' ' || *p == '\t' || *p == '\v' || *p == '\f'))
    {
      ++p;
    }
    const char* start = p;
    while (p != this->End && *p != '\n' && *p != '\r')
    {
      ++p;
    }
    this->P = p;
    const char* last = p;
    while (last != start && IsBlank(last[-1]))
    {
      --last;
    }
    return std::string_view(start, static_cast<std::size_t>(last - start));
  }

  std::size_t Remaining() const { return static_cast<std::size_t>(this->End - this->P); }
  /// The line of the last token read (of the last token of the input once at its end, so
  /// that "unexpected end" errors point at the last non-blank line).
  long long GetLine() const { return this->TokenLine; }

private:
  const char* P;
  const char* End;
  long long Line = 1;
  long long TokenLine = 1;
};

class Parser
{
public:
  Parser(const char* text, std::size_t size)
    : Lex(text, size)
  {
  }

  std::string Run(BVHDocument& doc)
  {
    if (!this->ParseHierarchy(doc) || !this->NameEndSites(doc) || !this->ParseMotion(doc))
    {
      return this->Error;
    }
    return std::string();
  }

private:
  bool Fail(long long line, const std::string& message)
  {
    this->Error = "line " + std::to_string(line) + ": " + message;
    return false;
  }

  bool FailHere(const std::string& message) { return this->Fail(this->Lex.GetLine(), message); }

  // A joint being parsed.
  struct Open
  {
    int Joint;
    bool HasOffset;
    bool HasChannels;
  };

  bool ParseHierarchy(BVHDocument& doc)
  {
    std::string_view tok;
    if (!this->Lex.Next(tok))
    {
      return this->FailHere("empty input, expected HIERARCHY");
    }
    if (tok != "HIERARCHY")
    {
      return this->FailHere("expected HIERARCHY, found " + Quote(tok));
    }
    std::vector<Open> stack;
    std::unordered_set<std::string_view> names;
    long long channels = 0;
    while (true)
    {
      if (!this->Lex.Next(tok))
      {
        if (stack.empty())
        {
          return doc.Joints.empty() ? this->FailHere("no ROOT in HIERARCHY")
                                    : this->FailHere("missing MOTION section");
        }
        return this->FailHere("unexpected end of input inside " +
          this->Describe(doc, stack.back().Joint) +
          " (unbalanced braces: " + std::to_string(stack.size()) + " still open)");
      }
      const long long line = this->Lex.GetLine();
      if (stack.empty())
      {
        if (tok == "MOTION")
        {
          if (doc.Joints.empty())
          {
            return this->FailHere("no ROOT in HIERARCHY before MOTION");
          }
          break;
        }
        if (tok == "}")
        {
          return this->FailHere("unbalanced '}' outside any joint");
        }
        if (tok != "ROOT")
        {
          return this->FailHere(doc.Joints.empty()
              ? "expected ROOT, found " + Quote(tok)
              : "expected ROOT or MOTION after a closed hierarchy, found " + Quote(tok));
        }
        if (!this->StartJoint(doc, -1, false, channels, names, stack))
        {
          return false;
        }
        continue;
      }
      Open& top = stack.back();
      BVHJoint& joint = doc.Joints[static_cast<std::size_t>(top.Joint)];
      if (tok == "OFFSET")
      {
        if (top.HasOffset)
        {
          return this->FailHere("second OFFSET in " + this->Describe(doc, top.Joint));
        }
        for (int i = 0; i < 3; ++i)
        {
          if (!this->Lex.Next(tok))
          {
            return this->FailHere(
              "unexpected end of input in the OFFSET of " + this->Describe(doc, top.Joint));
          }
          double v;
          if (!ParseNumber(tok, v))
          {
            return this->FailHere("OFFSET of " + this->Describe(doc, top.Joint) +
              " needs 3 numbers, found " + Quote(tok) +
              (tok == "CHANNELS" || tok == "}" ? std::string() : " (bad number)"));
          }
          joint.Offset[i] = v;
        }
        top.HasOffset = true;
      }
      else if (tok == "CHANNELS")
      {
        if (joint.IsEndSite)
        {
          return this->FailHere(
            "an End Site has no CHANNELS (in " + this->Describe(doc, top.Joint) + ")");
        }
        if (top.HasChannels)
        {
          return this->FailHere("second CHANNELS in " + this->Describe(doc, top.Joint));
        }
        if (!this->Lex.Next(tok))
        {
          return this->FailHere("unexpected end of input after CHANNELS");
        }
        long long count = 0;
        if (!ParseCount(tok, 6, count) || count < 1 || count > 6)
        {
          return this->FailHere("CHANNELS count must be 1 to 6, found " + Quote(tok));
        }
        joint.FirstChannel = static_cast<int>(channels);
        bool seen[6] = { false, false, false, false, false, false };
        for (long long i = 0; i < count; ++i)
        {
          if (!this->Lex.Next(tok))
          {
            return this->FailHere(
              "unexpected end of input in CHANNELS of " + this->Describe(doc, top.Joint));
          }
          BVHChannel c;
          if (!ChannelFromName(tok, c))
          {
            return this->FailHere("unknown channel name " + Quote(tok) + " in " +
              this->Describe(doc, top.Joint) + " (" + std::to_string(count) +
              " channels declared)");
          }
          if (seen[static_cast<int>(c)])
          {
            return this->FailHere(
              "duplicated channel " + Quote(tok) + " in " + this->Describe(doc, top.Joint));
          }
          seen[static_cast<int>(c)] = true;
          joint.Channels.push_back(c);
        }
        channels += count;
        if (channels > INT_MAX)
        {
          return this->FailHere("too many channels");
        }
        top.HasChannels = true;
      }
      else if (tok == "JOINT")
      {
        if (joint.IsEndSite)
        {
          return this->FailHere(
            "an End Site cannot have children (in " + this->Describe(doc, top.Joint) + ")");
        }
        if (!this->StartJoint(doc, top.Joint, false, channels, names, stack))
        {
          return false;
        }
      }
      else if (tok == "End")
      {
        if (joint.IsEndSite)
        {
          return this->FailHere(
            "an End Site cannot have children (in " + this->Describe(doc, top.Joint) + ")");
        }
        if (!this->StartJoint(doc, top.Joint, true, channels, names, stack))
        {
          return false;
        }
      }
      else if (tok == "}")
      {
        if (!top.HasOffset)
        {
          return this->Fail(line, this->Describe(doc, top.Joint) + " has no OFFSET");
        }
        if (!top.HasChannels && !joint.IsEndSite)
        {
          return this->Fail(line, this->Describe(doc, top.Joint) + " has no CHANNELS");
        }
        stack.pop_back();
      }
      else if (tok == "MOTION")
      {
        return this->FailHere("MOTION inside " + this->Describe(doc, stack.back().Joint) +
          " (unbalanced braces: " + std::to_string(stack.size()) + " still open)");
      }
      else if (tok == "ROOT")
      {
        return this->FailHere(
          "ROOT inside " + this->Describe(doc, top.Joint) + " (unbalanced braces?)");
      }
      else if (tok == "{")
      {
        return this->FailHere("unexpected '{' in " + this->Describe(doc, top.Joint));
      }
      else
      {
        return this->FailHere("unexpected " + Quote(tok) + " in " + this->Describe(doc, top.Joint) +
          " (expected OFFSET, CHANNELS, JOINT, End Site or '}')");
      }
    }
    doc.NumberOfChannels = static_cast<int>(channels);
    return true;
  }

  // After ROOT, JOINT or End: the name (or "Site"), then '{'.
  bool StartJoint(BVHDocument& doc,
    int parent,
    bool endSite,
    long long channelsBefore,
    std::unordered_set<std::string_view>& names,
    std::vector<Open>& stack)
  {
    std::string_view rest = this->Lex.RestOfLine();
    BVHJoint joint;
    joint.Parent = parent;
    joint.IsEndSite = endSite;
    if (endSite)
    {
      if (rest != "Site")
      {
        return this->FailHere(
          "expected 'End Site', found 'End " + Quote(rest).substr(1)); // keeps the closing quote
      }
    }
    else
    {
      const char* kind = parent < 0 ? "ROOT" : "JOINT";
      if (rest.empty())
      {
        return this->FailHere(std::string(kind) + " without a name");
      }
      if (rest.find_first_of("{}") != std::string_view::npos)
      {
        return this->FailHere(std::string(kind) + " name " + Quote(rest) +
          " contains a brace (put '{' on its own line)");
      }
      if (rest.find('\0') != std::string_view::npos)
      {
        return this->FailHere(std::string(kind) + " name " + Quote(rest) + " contains a NUL byte");
      }
      joint.Name.assign(rest.data(), rest.size());
    }
    const long long nameLine = this->Lex.GetLine();
    std::string_view tok;
    if (!this->Lex.Next(tok))
    {
      return this->FailHere("unexpected end of input, expected '{' after " +
        (endSite ? std::string("End Site") : Quote(rest)));
    }
    if (tok != "{")
    {
      return this->FailHere("expected '{' after " +
        (endSite ? std::string("End Site") : Quote(rest)) + ", found " + Quote(tok));
    }
    if (doc.Joints.size() >= static_cast<std::size_t>(INT_MAX))
    {
      return this->FailHere("too many joints");
    }
    if (!endSite)
    {
      // The view points into the input, which outlives the parse.
      if (!names.insert(rest).second)
      {
        return this->Fail(nameLine, "duplicate joint name " + Quote(rest));
      }
    }
    // A ROOT/JOINT gets its own when its CHANNELS are read; an End Site keeps this one.
    joint.FirstChannel = static_cast<int>(channelsBefore);
    doc.Joints.push_back(std::move(joint));
    stack.push_back(Open{ static_cast<int>(doc.Joints.size() - 1), false, false });
    return true;
  }

  std::string Describe(const BVHDocument& doc, int j) const
  {
    const BVHJoint& joint = doc.Joints[static_cast<std::size_t>(j)];
    if (joint.IsEndSite)
    {
      return "the End Site of " + Quote(doc.Joints[static_cast<std::size_t>(joint.Parent)].Name);
    }
    return (joint.Parent < 0 ? "ROOT " : "JOINT ") + Quote(joint.Name);
  }

  // "<Parent>_End", made unique against every file name and earlier End Site.
  bool NameEndSites(BVHDocument& doc)
  {
    std::unordered_set<std::string> taken;
    taken.reserve(doc.Joints.size());
    for (const BVHJoint& j : doc.Joints)
    {
      if (!j.IsEndSite)
      {
        taken.insert(j.Name);
      }
    }
    std::unordered_map<std::string, long long> nextSuffix;
    for (BVHJoint& j : doc.Joints)
    {
      if (!j.IsEndSite)
      {
        continue;
      }
      const std::string base = doc.Joints[static_cast<std::size_t>(j.Parent)].Name + "_End";
      std::string name = base;
      auto it = nextSuffix.find(base);
      long long k = (it == nextSuffix.end()) ? 1 : it->second;
      if (k > 1)
      {
        name = base + std::to_string(k);
      }
      while (!taken.insert(name).second)
      {
        ++k;
        name = base + std::to_string(k);
      }
      nextSuffix[base] = k + 1;
      j.Name = std::move(name);
    }
    return true;
  }

  bool ParseMotion(BVHDocument& doc)
  {
    std::string_view tok;
    if (!this->Lex.Next(tok) || tok != "Frames:")
    {
      return this->FailHere("expected 'Frames:' after MOTION, found " +
        (tok.empty() ? std::string("end of input") : Quote(tok)));
    }
    if (!this->Lex.Next(tok))
    {
      return this->FailHere("unexpected end of input after 'Frames:'");
    }
    long long frames = 0;
    if (!ParseCount(tok, INT_MAX, frames))
    {
      return this->FailHere("Frames: must be a positive integer, found " + Quote(tok));
    }
    if (frames > INT_MAX)
    {
      return this->FailHere("Frames: " + Quote(tok) + " is too large");
    }
    if (frames == 0)
    {
      return this->FailHere("Frames: 0, a take needs at least one frame");
    }
    std::string_view tok2;
    if (!this->Lex.Next(tok) || tok != "Frame" || !this->Lex.Next(tok2) || tok2 != "Time:")
    {
      return this->FailHere("expected 'Frame Time:' after the frame count");
    }
    if (!this->Lex.Next(tok))
    {
      return this->FailHere("unexpected end of input after 'Frame Time:'");
    }
    double frameTime = 0.0;
    if (!ParseNumber(tok, frameTime))
    {
      return this->FailHere("Frame Time: bad number " + Quote(tok));
    }
    if (!(frameTime > 0.0))
    {
      return this->FailHere("Frame Time: must be positive, found " + Quote(tok));
    }
    doc.NumberOfFrames = static_cast<int>(frames);
    doc.FrameTime = frameTime;

    // Both factors are below 2^31: no overflow in 64 bits.
    const std::uint64_t expected =
      static_cast<std::uint64_t>(frames) * static_cast<std::uint64_t>(doc.NumberOfChannels);
    // Every value takes at least one byte and one separator (but the last): a count beyond
    // this bound cannot be satisfied, and is reported without allocating for it.
    const std::uint64_t bound = (static_cast<std::uint64_t>(this->Lex.Remaining()) + 1) / 2;
    const std::string shape = std::to_string(expected) + " motion values (" +
      std::to_string(frames) + " frames x " + std::to_string(doc.NumberOfChannels) + " channels)";
    if (expected > bound)
    {
      // Count what is there for the message, without storing it.
      std::uint64_t found = 0;
      while (this->Lex.Next(tok))
      {
        ++found;
      }
      return this->FailHere("expected " + shape + ", found " + std::to_string(found) +
        " (the input is too short for the declared Frames:)");
    }
    if (expected > static_cast<std::uint64_t>(doc.Motion.max_size()))
    {
      return this->FailHere("too many motion values");
    }
    doc.Motion.resize(static_cast<std::size_t>(expected));
    double* values = doc.Motion.data();
    std::size_t n = 0;
    const std::size_t total = static_cast<std::size_t>(expected);
    while (n < total)
    {
      if (!this->Lex.Next(tok))
      {
        return this->FailHere("expected " + shape + ", found " + std::to_string(n) +
          " (fewer motion values than Frames x channels)");
      }
      if (!ParseNumber(tok, values[n]))
      {
        const std::size_t c = static_cast<std::size_t>(doc.NumberOfChannels);
        return this->FailHere("bad number " + Quote(tok) + " in the motion data (frame " +
          std::to_string(n / c) + ", channel " + std::to_string(n % c) + ")");
      }
      ++n;
    }
    if (this->Lex.Next(tok))
    {
      return this->FailHere("extra data " + Quote(tok) + " after the " + shape +
        " (more motion values than Frames x channels)");
    }
    return true;
  }

  Lexer Lex;
  std::string Error;
};

// Position and rotation of a joint's channels at a frame (position in the parent's frame,
// rotation as a quaternion and as a matrix).
struct ChannelValues
{
  Vec3 Position = Vec3(0.0);
  // Rotation channels in order: axis (0..2) and angle in radians.
  int Axis[6];
  double Angle[6];
  int NumberOfRotations = 0;
};

ChannelValues GetChannels(const BVHDocument& doc, int joint, int frame)
{
  ChannelValues v;
  const BVHJoint& j = doc.Joints[static_cast<std::size_t>(joint)];
  if (doc.NumberOfFrames <= 0 || doc.NumberOfChannels <= 0 || j.Channels.empty() ||
    j.Channels.size() > 6)
  {
    return v;
  }
  const std::size_t c = static_cast<std::size_t>(doc.NumberOfChannels);
  const std::size_t f =
    static_cast<std::size_t>(std::min(std::max(frame, 0), doc.NumberOfFrames - 1));
  // Tolerate hand-made documents: channels outside the motion array read as 0.
  if (j.FirstChannel < 0 || static_cast<std::size_t>(j.FirstChannel) + j.Channels.size() > c ||
    doc.Motion.size() / c <= f)
  {
    return v;
  }
  const double* row = doc.Motion.data() + f * c + static_cast<std::size_t>(j.FirstChannel);
  for (std::size_t i = 0; i < j.Channels.size(); ++i)
  {
    const int k = static_cast<int>(j.Channels[i]);
    if (k < 3)
    {
      v.Position[k] = row[i];
    }
    else if (k < 6)
    {
      v.Axis[v.NumberOfRotations] = k - 3;
      v.Angle[v.NumberOfRotations] = row[i] * kDegToRad;
      ++v.NumberOfRotations;
    }
  }
  return v;
}

// R = R_c1 * R_c2 * ... from elementary rotations (column vectors).
glm::dmat3 RotationMatrix(const ChannelValues& v)
{
  glm::dmat3 r(1.0);
  for (int i = 0; i < v.NumberOfRotations; ++i)
  {
    const double c = std::cos(v.Angle[i]);
    const double s = std::sin(v.Angle[i]);
    glm::dmat3 e(1.0); // e[col][row]
    const int a = v.Axis[i];
    const int b = (a + 1) % 3;
    const int d = (a + 2) % 3;
    // Rotation about axis a: in the (b, d) plane, b -> c b + s d.
    e[b][b] = c;
    e[b][d] = s;
    e[d][b] = -s;
    e[d][d] = c;
    r = r * e;
  }
  return r;
}

Quat RotationQuat(const ChannelValues& v)
{
  Quat q(1.0, 0.0, 0.0, 0.0); // (w, x, y, z)
  for (int i = 0; i < v.NumberOfRotations; ++i)
  {
    const double s = std::sin(0.5 * v.Angle[i]);
    const Quat e(std::cos(0.5 * v.Angle[i]),
      v.Axis[i] == 0 ? s : 0.0,
      v.Axis[i] == 1 ? s : 0.0,
      v.Axis[i] == 2 ? s : 0.0);
    q = q * e;
  }
  return q;
}

Quat SlerpShortest(const Quat& a, Quat b, double t)
{
  double d = glm::dot(a, b);
  if (d < 0.0)
  {
    b = -b;
    d = -d;
  }
  if (d > 0.9999999)
  {
    return glm::normalize(a * (1.0 - t) + b * t);
  }
  const double theta = std::acos(std::min(d, 1.0));
  const double s = std::sin(theta);
  return glm::normalize(a * (std::sin((1.0 - t) * theta) / s) + b * (std::sin(t * theta) / s));
}

Mat4 Compose(const Vec3& t, const glm::dmat3& r)
{
  Mat4 m(r);
  m[3] = glm::dvec4(t, 1.0);
  return m;
}

bool ValidJoint(const BVHDocument& doc, int joint)
{
  return joint >= 0 && static_cast<std::size_t>(joint) < doc.Joints.size();
}

} // namespace

const char* BVHChannelName(BVHChannel c)
{
  switch (c)
  {
    case BVHChannel::Xposition:
      return "Xposition";
    case BVHChannel::Yposition:
      return "Yposition";
    case BVHChannel::Zposition:
      return "Zposition";
    case BVHChannel::Xrotation:
      return "Xrotation";
    case BVHChannel::Yrotation:
      return "Yrotation";
    case BVHChannel::Zrotation:
      return "Zrotation";
  }
  return "";
}

std::string ParseBVH(const char* text, std::size_t size, BVHDocument& out)
{
  out = BVHDocument();
  if (!text && size > 0)
  {
    return "line 1: no input";
  }
  try
  {
    BVHDocument doc;
    Parser parser(text ? text : "", text ? size : 0);
    std::string error = parser.Run(doc);
    if (error.empty())
    {
      out = std::move(doc);
    }
    return error;
  }
  catch (const std::bad_alloc&)
  {
    out = BVHDocument();
    return "line 1: out of memory";
  }
  catch (const std::exception& e)
  {
    out = BVHDocument();
    return std::string("line 1: internal error: ") + e.what();
  }
}

std::string ReadBVHFile(const std::string& path, BVHDocument& out)
{
  out = BVHDocument();
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (!file)
  {
    return "cannot open file '" + path + "'";
  }
  std::string data;
  bool ok = true;
  try
  {
    char buffer[1 << 16];
    std::size_t n;
    while ((n = std::fread(buffer, 1, sizeof(buffer), file)) > 0)
    {
      data.append(buffer, n);
    }
    ok = !std::ferror(file); // e.g. a directory
  }
  catch (const std::exception&)
  {
    ok = false;
  }
  std::fclose(file);
  if (!ok)
  {
    return "cannot read file '" + path + "'";
  }
  return ParseBVH(data.data(), data.size(), out);
}

Mat4 BVHLocalTransform(const BVHDocument& doc, int joint, int frame)
{
  if (!ValidJoint(doc, joint))
  {
    return Mat4(1.0);
  }
  const ChannelValues v = GetChannels(doc, joint, frame);
  return Compose(
    doc.Joints[static_cast<std::size_t>(joint)].Offset + v.Position, RotationMatrix(v));
}

Mat4 BVHRestLocalTransform(const BVHDocument& doc, int joint)
{
  if (!ValidJoint(doc, joint))
  {
    return Mat4(1.0);
  }
  Mat4 m(1.0);
  m[3] = glm::dvec4(doc.Joints[static_cast<std::size_t>(joint)].Offset, 1.0);
  return m;
}

double BVHDuration(const BVHDocument& doc)
{
  return doc.NumberOfFrames > 1 ? (doc.NumberOfFrames - 1) * doc.FrameTime : 0.0;
}

bool SampleBVH(const BVHDocument& doc, double time, bool nearestFrame, Span<Mat4> poseLocal)
{
  const std::size_t nj = doc.Joints.size();
  if (poseLocal.size() != nj)
  {
    return false;
  }
  int f0 = 0;
  double a = 0.0;
  if (doc.NumberOfFrames > 1 && doc.FrameTime > 0.0 && std::isfinite(doc.FrameTime))
  {
    const double last = static_cast<double>(doc.NumberOfFrames - 1);
    double u = time / doc.FrameTime;
    if (!(u > 0.0)) // also NaN
    {
      u = 0.0;
    }
    if (u >= last)
    {
      f0 = doc.NumberOfFrames - 1;
    }
    else if (nearestFrame)
    {
      f0 = std::min(static_cast<int>(std::floor(u + 0.5)), doc.NumberOfFrames - 1);
    }
    else
    {
      f0 = static_cast<int>(std::floor(u));
      a = u - f0;
    }
  }
  for (std::size_t j = 0; j < nj; ++j)
  {
    const int ji = static_cast<int>(j);
    if (a == 0.0)
    {
      poseLocal[j] = BVHLocalTransform(doc, ji, f0);
      continue;
    }
    const ChannelValues v0 = GetChannels(doc, ji, f0);
    const ChannelValues v1 = GetChannels(doc, ji, f0 + 1);
    const Vec3 t = doc.Joints[j].Offset + v0.Position * (1.0 - a) + v1.Position * a;
    const Quat q = SlerpShortest(RotationQuat(v0), RotationQuat(v1), a);
    poseLocal[j] = Compose(t, glm::mat3_cast(q));
  }
  return true;
}

bool BVHLocalToWorld(const BVHDocument& doc, Span<const Mat4> poseLocal, Span<Mat4> poseWorld)
{
  const std::size_t nj = doc.Joints.size();
  if (poseLocal.size() != nj || poseWorld.size() != nj)
  {
    return false;
  }
  for (std::size_t j = 0; j < nj; ++j)
  {
    const int p = doc.Joints[j].Parent;
    if (p >= 0 && static_cast<std::size_t>(p) < j)
    {
      poseWorld[j] = poseWorld[static_cast<std::size_t>(p)] * poseLocal[j];
    }
    else
    {
      poseWorld[j] = poseLocal[j];
    }
  }
  return true;
}

std::string ConvertBVH(BVHDocument& doc, double scale, BVHUpAxis fileUpAxis)
{
  if (!(scale > 0.0) || !std::isfinite(scale))
  {
    return "scale must be finite and positive";
  }
  // C e_i = sign[i] e_axis[i].
  int axis[3] = { 0, 1, 2 };
  double sign[3] = { 1.0, 1.0, 1.0 };
  if (fileUpAxis == BVHUpAxis::Z)
  {
    // (x, y, z) -> (x, z, -y): e_y -> -e_z, e_z -> e_y.
    axis[1] = 2;
    sign[1] = -1.0;
    axis[2] = 1;
  }
  const std::size_t c = static_cast<std::size_t>(std::max(doc.NumberOfChannels, 0));
  const std::size_t frames = c > 0
    ? std::min(doc.Motion.size() / c, static_cast<std::size_t>(std::max(doc.NumberOfFrames, 0)))
    : 0;
  for (BVHJoint& j : doc.Joints)
  {
    Vec3 o(0.0);
    for (int i = 0; i < 3; ++i)
    {
      o[axis[i]] = sign[i] * scale * j.Offset[i];
    }
    j.Offset = o;
    const bool inRange =
      j.FirstChannel >= 0 && static_cast<std::size_t>(j.FirstChannel) + j.Channels.size() <= c;
    for (std::size_t k = 0; k < j.Channels.size(); ++k)
    {
      const int ch = static_cast<int>(j.Channels[k]);
      if (ch < 0 || ch > 5)
      {
        continue;
      }
      const bool position = ch < 3;
      const int i = ch % 3;
      const double factor = sign[i] * (position ? scale : 1.0);
      j.Channels[k] = static_cast<BVHChannel>((position ? 0 : 3) + axis[i]);
      if (factor != 1.0 && inRange)
      {
        const std::size_t col = static_cast<std::size_t>(j.FirstChannel) + k;
        for (std::size_t f = 0; f < frames; ++f)
        {
          doc.Motion[f * c + col] *= factor;
        }
      }
    }
  }
  return std::string();
}

} // namespace armature
