// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "ArmatureGLTFLoader.h"

#include "vtkCommand.h"
#include "vtkImageData.h" // Model::Images holds vtkImageData (moved out and back while loading)
#include "vtkNew.h"
#include "vtk_jsoncpp.h" // VTK::IOGeometry's JSON library, also behind vtkGLTFDocumentLoader

#include <algorithm>
#include <array>
#include <climits>
#include <cstdint>
#include <exception>
#include <fstream>
#include <iterator>
#include <sstream>
#include <utility>

namespace armature
{
namespace gltf
{

namespace
{

using Loader = vtkGLTFDocumentLoader;

/// Collects the loader's error and warning messages, so they are reported once, through the
/// reader, instead of going to the output window.
class LoaderMessages : public vtkCommand
{
public:
  static LoaderMessages* New() { return new LoaderMessages; }
  std::vector<std::string> Errors;
  std::vector<std::string> Warnings;

  void Execute(vtkObject*, unsigned long event, void* data) override
  {
    std::string text = data ? static_cast<const char*>(data) : "";
    // Keep the message only: drop "ERROR: In <file>, line N\n<class> (0x...): ".
    const std::size_t line = text.find('\n');
    const std::size_t prefix = text.find("): ", line == std::string::npos ? 0 : line);
    if (prefix != std::string::npos)
    {
      text = text.substr(prefix + 3);
    }
    // One line: JSON parse errors come as "* Line 1, Column 2\n  Syntax error: ...".
    std::string oneLine;
    for (const char c : text)
    {
      const char d = c == '\n' || c == '\r' || c == '\t' ? ' ' : c;
      if (!(d == ' ' && (oneLine.empty() || oneLine.back() == ' ')))
      {
        oneLine += d;
      }
    }
    while (!oneLine.empty() && oneLine.back() == ' ')
    {
      oneLine.pop_back();
    }
    (event == vtkCommand::ErrorEvent ? this->Errors : this->Warnings).push_back(oneLine);
  }

  std::string Joined() const
  {
    std::string all;
    for (const std::string& e : this->Errors)
    {
      all += (all.empty() ? "" : "; ") + e;
    }
    return all;
  }
};

bool ParseJson(const std::string& text, Json::Value& root)
{
  Json::CharReaderBuilder builder;
  std::string errors;
  std::istringstream in(text);
  return Json::parseFromStream(builder, in, &root, &errors);
}

/// "" when `value` is absent, or an array of `count` numbers; else what it is.
std::string FixedNumbers(const Json::Value& object, const char* key, Json::ArrayIndex count)
{
  const Json::Value& value = object[key];
  if (value.isNull())
  {
    return std::string();
  }
  std::ostringstream problem;
  problem << key << " must be an array of " << count << " numbers, ";
  if (!value.isArray())
  {
    problem << "it is not an array";
    return problem.str();
  }
  if (value.size() != count)
  {
    problem << "it has " << value.size() << " values";
    return problem.str();
  }
  for (Json::ArrayIndex i = 0; i < count; ++i)
  {
    if (!value[i].isNumeric())
    {
      problem << "value " << i << " is not a number";
      return problem.str();
    }
  }
  return std::string();
}

/// "" when `value` is absent (and `required` is false) or an index into `array`; else why not
/// ("... uses node 9, which does not exist (the file has 3 nodes)").
std::string CheckIndex(const Json::Value& value,
  const Json::Value& array,
  const std::string& what,
  const char* kind,
  bool required = false)
{
  if (value.isNull() && !required)
  {
    return std::string();
  }
  const Json::ArrayIndex size = array.isArray() ? array.size() : 0;
  std::ostringstream problem;
  if (value.isNull())
  {
    problem << what << " has no " << kind;
  }
  else if (!value.isIntegral() || value.asLargestInt() < 0 || value.asLargestInt() >= size)
  {
    problem << what << " uses " << kind << " " << value.toStyledString().substr(0, 24)
            << ", which does not exist (the file has " << size << " " << kind << "s)";
  }
  std::string text = problem.str();
  text.erase(std::remove(text.begin(), text.end(), '\n'), text.end());
  return text;
}

/// The references VTK 9.1's loader ignores or cannot read, checked before it runs: a required
/// extension it does not support (glTF requires a reader to refuse the file: Draco-compressed
/// or quantized meshes would otherwise be read as garbage), the scene index, a scene's root
/// nodes, a skin's skeleton root and an animation channel's target node (a negative one is
/// read as "no node" and the channel dropped, as glTF drops a channel without one).
std::string CheckReferences(const Json::Value& root, const std::vector<std::string>& supported)
{
  const Json::Value& required = root["extensionsRequired"];
  for (Json::ArrayIndex i = 0; required.isArray() && i < required.size(); ++i)
  {
    const std::string name = required[i].isString() ? required[i].asString() : "?";
    if (std::find(supported.begin(), supported.end(), name) == supported.end())
    {
      return "the file requires the glTF extension " + name +
        ", which this reader does not support (its meshes or animations cannot be read "
        "without it)";
    }
  }
  const Json::Value& nodes = root["nodes"];
  const Json::Value& scenes = root["scenes"];
  std::string problem = CheckIndex(root["scene"], scenes, "the document's default scene", "scene");
  for (Json::ArrayIndex s = 0; problem.empty() && scenes.isArray() && s < scenes.size(); ++s)
  {
    const Json::Value& roots = scenes[s].isObject() ? scenes[s]["nodes"] : Json::Value();
    for (Json::ArrayIndex k = 0; problem.empty() && roots.isArray() && k < roots.size(); ++k)
    {
      problem = CheckIndex(
        roots[k], nodes, "scene " + std::to_string(s) + " root " + std::to_string(k), "node", true);
    }
  }
  const Json::Value& skins = root["skins"];
  for (Json::ArrayIndex k = 0; problem.empty() && skins.isArray() && k < skins.size(); ++k)
  {
    if (!skins[k].isObject())
    {
      continue;
    }
    const std::string what = "skin " + std::to_string(k);
    problem = CheckIndex(skins[k]["skeleton"], nodes, what + " skeleton", "node");
  }
  const Json::Value& animations = root["animations"];
  for (Json::ArrayIndex a = 0; problem.empty() && animations.isArray() && a < animations.size();
       ++a)
  {
    const Json::Value& channels =
      animations[a].isObject() ? animations[a]["channels"] : Json::Value();
    for (Json::ArrayIndex c = 0; problem.empty() && channels.isArray() && c < channels.size(); ++c)
    {
      const Json::Value& target = channels[c].isObject() ? channels[c]["target"] : Json::Value();
      if (!target.isObject())
      {
        continue;
      }
      const std::string what = "animation " + std::to_string(a) + " channel " + std::to_string(c);
      // An index past the nodes is reported with the channel's path once the clip is read.
      const Json::Value& node = target["node"];
      if (!(node.isIntegral() && node.asLargestInt() >= 0))
      {
        problem = CheckIndex(node, nodes, what, "node");
      }
    }
  }
  return problem;
}

/// Checks the parts of the JSON document of `file` (a .gltf, or the JSON chunk of a .glb) that
/// VTK 9.1's vtkGLTFDocumentLoader::LoadModelMetaDataFromFile trusts, before it runs: a node
/// "matrix" that is not 16 numbers (the loader then composes a transform from TRS vectors it
/// never filled, a wild read), and node "translation", "rotation", "scale" of the wrong size
/// (which it replaces by defaults with a mere warning), and a GLB whose chunks do not fill the
/// length its header declares (the loader reads on without end). Returns "" or what is wrong
/// ("node 0 ('root'): matrix must be an array of 16 numbers, it has 12 values"). A document
/// that does not parse, or a GLB container it cannot find the JSON chunk of, passes: the loader
/// reports those.
std::string CheckDocumentForLoader(const std::string& file,
  bool glb,
  const std::vector<std::string>& supportedExtensions,
  std::vector<std::vector<std::string>>* targetNames,
  std::vector<std::vector<std::array<int, 2>>>* samplerFloat64,
  std::vector<std::vector<double>>* nodeTRS)
{
  std::ifstream in(file, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (glb)
  {
    // Header (magic, version, length), then the first chunk: length, type "JSON", data.
    auto u32 = [&text](std::size_t at)
    {
      std::uint32_t v = 0;
      for (int k = 3; k >= 0; --k)
      {
        v = (v << 8) | static_cast<unsigned char>(text[at + static_cast<std::size_t>(k)]);
      }
      return v;
    };
    if (text.size() < 20 || u32(16) != 0x4E4F534Au || u32(12) > text.size() - 20)
    {
      return std::string();
    }
    // VTK 9.1 walks the chunks up to the header's length and does not stop when the last one
    // leaves fewer bytes than a chunk header: it reads on without end, appending to a list
    // until memory runs out. So within a declared length the file holds, the chunks must fill
    // it exactly. (A declared length past the file's end the loader reports itself.)
    const std::uint64_t declared = u32(8);
    if (declared <= text.size())
    {
      std::uint64_t at = 20 + static_cast<std::uint64_t>(u32(12));
      for (int chunk = 1; at < declared; ++chunk)
      {
        const std::string where = "GLB chunk " + std::to_string(chunk) + " starts at byte " +
          std::to_string(at) + " of the " + std::to_string(declared) + " the header declares";
        if (declared - at < 8)
        {
          return where + ": only " + std::to_string(declared - at) +
            " bytes are left, too few for a chunk header (8)";
        }
        const std::uint64_t length = u32(static_cast<std::size_t>(at));
        if (length > declared - at - 8)
        {
          return where + " and is " + std::to_string(length) + " bytes long, past that length";
        }
        at += 8 + length;
      }
      if (at > declared)
      {
        return "the GLB JSON chunk (" + std::to_string(u32(12)) + " bytes) ends past the " +
          std::to_string(declared) + " bytes the header declares";
      }
    }
    text = text.substr(20, u32(12));
  }
  Json::Value root;
  if (!ParseJson(text, root) || !root.isObject())
  {
    return std::string(); // the loader reports a document that is not a JSON object
  }
  // Morph target names, as exporters (Blender) write them: mesh.extras.targetNames. Names that
  // are not all strings are left out.
  const Json::Value& meshes = root["meshes"];
  if (targetNames && meshes.isArray())
  {
    targetNames->assign(meshes.size(), std::vector<std::string>());
    for (Json::ArrayIndex m = 0; m < meshes.size(); ++m)
    {
      const Json::Value& mesh = meshes[m];
      const Json::Value* names = nullptr;
      if (mesh.isObject() && mesh["extras"].isObject() && mesh["extras"]["targetNames"].isArray())
      {
        names = &mesh["extras"]["targetNames"];
      }
      std::vector<std::string>& out = (*targetNames)[m];
      for (Json::ArrayIndex k = 0; names && k < names->size(); ++k)
      {
        if (!(*names)[k].isString())
        {
          out.clear();
          break;
        }
        out.push_back((*names)[k].asString());
      }
    }
  }
  // The float64 key times and values Armature's writer adds to a sampler:
  // sampler.extras.armature.inputFloat64 / outputFloat64, two buffer view indices.
  const Json::Value& animations = root["animations"];
  if (samplerFloat64 && animations.isArray())
  {
    samplerFloat64->assign(animations.size(), std::vector<std::array<int, 2>>());
    for (Json::ArrayIndex a = 0; a < animations.size(); ++a)
    {
      const Json::Value& samplers =
        animations[a].isObject() ? animations[a]["samplers"] : Json::Value();
      for (Json::ArrayIndex k = 0; samplers.isArray() && k < samplers.size(); ++k)
      {
        std::array<int, 2> views = { { -1, -1 } };
        const Json::Value& sampler = samplers[k];
        if (sampler.isObject() && sampler["extras"].isObject() &&
          sampler["extras"].isMember("armature"))
        {
          const Json::Value& extra = sampler["extras"]["armature"];
          views = { { -2, -2 } }; // present but not two view indices
          if (extra.isObject() && extra["inputFloat64"].isUInt() &&
            extra["outputFloat64"].isUInt() &&
            extra["inputFloat64"].asUInt() <= static_cast<unsigned>(INT_MAX) &&
            extra["outputFloat64"].asUInt() <= static_cast<unsigned>(INT_MAX))
          {
            views = { { static_cast<int>(extra["inputFloat64"].asUInt()),
              static_cast<int>(extra["outputFloat64"].asUInt()) } };
          }
        }
        (*samplerFloat64)[a].push_back(views);
      }
    }
  }
  // Node translation / rotation / scale as the JSON's doubles (VTK's loader keeps floats).
  const Json::Value& jsonNodes = root["nodes"];
  if (nodeTRS && jsonNodes.isArray())
  {
    nodeTRS->assign(jsonNodes.size(), std::vector<double>());
    for (Json::ArrayIndex n = 0; n < jsonNodes.size(); ++n)
    {
      const Json::Value& node = jsonNodes[n];
      if (!node.isObject())
      {
        continue;
      }
      std::vector<double> trs = { 0, 0, 0, 0, 0, 0, 1, 1, 1, 1 };
      bool ok = true;
      std::size_t at = 0;
      for (const auto& property : { std::make_pair("translation", 3u),
             std::make_pair("rotation", 4u),
             std::make_pair("scale", 3u) })
      {
        const Json::Value& v = node[property.first];
        if (!v.isNull())
        {
          ok = ok && v.isArray() && v.size() == property.second;
          for (Json::ArrayIndex i = 0; ok && i < property.second; ++i)
          {
            ok = v[i].isNumeric();
            trs[at + i] = ok ? v[i].asDouble() : 0;
          }
        }
        at += property.second;
      }
      if (ok)
      {
        (*nodeTRS)[n] = std::move(trs);
      }
    }
  }
  std::string problem = CheckReferences(root, supportedExtensions);
  if (!problem.empty())
  {
    return problem;
  }
  const Json::Value& nodes = root["nodes"];
  if (!nodes.isArray())
  {
    return std::string();
  }
  for (Json::ArrayIndex i = 0; i < nodes.size(); ++i)
  {
    const Json::Value& node = nodes[i];
    if (!node.isObject())
    {
      continue;
    }
    problem = FixedNumbers(node, "matrix", 16);
    for (const auto& trs : { std::make_pair("translation", 3u),
           std::make_pair("rotation", 4u),
           std::make_pair("scale", 3u) })
    {
      if (problem.empty())
      {
        problem = FixedNumbers(node, trs.first, trs.second);
      }
    }
    if (problem.empty() && !node["matrix"].isNull() &&
      (!node["translation"].isNull() || !node["rotation"].isNull() || !node["scale"].isNull()))
    {
      problem = "a matrix and translation, rotation or scale together (glTF allows one or "
                "the other)";
    }
    if (!problem.empty())
    {
      std::ostringstream what;
      what << "node " << i;
      const Json::Value& name = node["name"];
      if (name.isString())
      {
        what << " ('" << name.asString() << "')";
      }
      what << ": " << problem;
      return what.str();
    }
  }
  return std::string();
}

/// Checks the declared byteLength of every embedded buffer (a data URI) in the loader's buffer
/// metadata (`model.BufferMetaData`, the JSON "buffers" array) against the bytes its base64
/// text can hold, before LoadModelData: VTK 9.1 allocates an embedded buffer at its declared
/// byteLength before decoding it, so a 2 GB byteLength over a few bytes of base64 would
/// allocate 2 GB. Returns "" or what is wrong ("buffer 0 declares a byteLength of 2147483647
/// but its data URI holds at most 336 bytes"). Malformed metadata passes: the loader reports it.
std::string CheckEmbeddedBufferLengths(const Loader::Model& model)
{
  Json::Value buffers;
  if (!ParseJson(model.BufferMetaData, buffers) || !buffers.isArray())
  {
    return std::string();
  }
  for (Json::ArrayIndex i = 0; i < buffers.size(); ++i)
  {
    const Json::Value& buffer = buffers[i];
    if (!buffer.isObject())
    {
      continue;
    }
    const Json::Value& uri = buffer["uri"];
    const Json::Value& length = buffer["byteLength"];
    if (!uri.isString() || !length.isNumeric())
    {
      continue;
    }
    const std::string text = uri.asString();
    if (text.compare(0, 5, "data:") != 0)
    {
      continue; // an external file: the loader compares its size with byteLength first
    }
    // The loader decodes what follows the last comma.
    const std::size_t comma = text.rfind(',');
    const std::size_t base64 =
      comma == std::string::npos ? text.size() - 5 : text.size() - comma - 1;
    const std::size_t groups = (base64 + 3) / 4; // 4 base64 characters hold 3 bytes
    const double capacity = 3.0 * static_cast<double>(groups);
    const double declared = length.asDouble();
    if (!(declared >= 1) || declared > capacity)
    {
      std::ostringstream what;
      what.precision(17);
      what << "buffer " << i << " declares a byteLength of " << declared
           << (declared >= 1 ? "" : " (at least 1 is required)")
           << " but its data URI holds at most " << capacity << " bytes";
      return what.str();
    }
  }
  return std::string();
}

} // namespace

std::string LoadModel(const std::string& file,
  bool glb,
  std::shared_ptr<vtkGLTFDocumentLoader::Model>& model,
  std::vector<std::string>& warnings,
  std::vector<std::vector<std::string>>* targetNames,
  std::vector<std::vector<std::array<int, 2>>>* samplerFloat64,
  std::vector<std::vector<double>>* nodeTRS)
{
  model.reset();
  if (nodeTRS)
  {
    nodeTRS->clear();
  }
  if (targetNames)
  {
    targetNames->clear();
  }
  if (samplerFloat64)
  {
    samplerFloat64->clear();
  }
  vtkNew<vtkGLTFDocumentLoader> loader;
  vtkNew<LoaderMessages> messages;
  loader->AddObserver(vtkCommand::ErrorEvent, messages);
  loader->AddObserver(vtkCommand::WarningEvent, messages);
  // VTK's loader reads the JSON with jsoncpp, whose accessors throw on a value of the wrong
  // type (a document that is an array, "nodes" an object, a count given as a string...):
  // every loader call is guarded, and an exception is a read error.
  std::string thrown;
  auto guarded = [&thrown](auto&& call) -> bool
  {
    try
    {
      return call();
    }
    catch (const std::exception& e)
    {
      thrown = e.what();
    }
    catch (...)
    {
      thrown = "unknown exception";
    }
    return false;
  };
  auto notGLTF = [&thrown]() { return "not a valid glTF 2.0 document (" + thrown + ")"; };
  std::string documentError;
  if (!guarded(
        [&]
        {
          documentError = CheckDocumentForLoader(
            file, glb, loader->GetSupportedExtensions(), targetNames, samplerFloat64, nodeTRS);
          return true;
        }))
  {
    return notGLTF();
  }
  if (!documentError.empty())
  {
    return documentError;
  }
  if (!guarded([&] { return loader->LoadModelMetaDataFromFile(file); }) ||
    !messages->Errors.empty())
  {
    return !thrown.empty()       ? notGLTF()
      : messages->Errors.empty() ? "not a valid glTF 2.0 document"
                                 : messages->Joined();
  }
  std::shared_ptr<Loader::Model> loaded = loader->GetInternalModel();
  if (!loaded)
  {
    return "the loader returned no model";
  }
  // Let the loader load the buffers only (see ArmatureGLTFAccessor.h for why): its own
  // extraction of meshes, animations, skins and images is skipped by handing it a model
  // without them, and they are put back afterwards.
  std::vector<Loader::Mesh> meshes;
  std::vector<Loader::Animation> animations;
  std::vector<Loader::Skin> skins;
  std::vector<Loader::Image> images;
  meshes.swap(loaded->Meshes);
  animations.swap(loaded->Animations);
  skins.swap(loaded->Skins);
  images.swap(loaded->Images);
  std::vector<char> glbBuffer;
  if (glb && !guarded([&] { return loader->LoadFileBuffer(file, glbBuffer); }))
  {
    return !thrown.empty()       ? notGLTF()
      : messages->Errors.empty() ? "no binary chunk"
                                 : messages->Joined();
  }
  std::string bufferError;
  if (!guarded(
        [&]
        {
          bufferError = CheckEmbeddedBufferLengths(*loaded);
          return true;
        }))
  {
    return notGLTF();
  }
  if (!bufferError.empty())
  {
    return bufferError;
  }
  const bool buffersLoaded = guarded([&] { return loader->LoadModelData(glbBuffer); });
  if (!thrown.empty())
  {
    return notGLTF();
  }
  if (!glbBuffer.empty() && loaded->Buffers.size() >= 2 && loaded->Buffers[1].empty())
  {
    // VTK 9.1 stores the GLB chunk as buffer 0 and then appends an empty copy of the JSON's
    // buffer 0 (which has no uri), shifting every further buffer by one. Buffers have at
    // least one byte in glTF, so an empty one is that copy.
    loaded->Buffers.erase(loaded->Buffers.begin() + 1);
  }
  meshes.swap(loaded->Meshes);
  animations.swap(loaded->Animations);
  skins.swap(loaded->Skins);
  images.swap(loaded->Images);
  if (!buffersLoaded || !messages->Errors.empty())
  {
    // The loader's message names the buffer but not the usual cause.
    const std::string why = messages->Joined();
    return why.empty()                              ? "cannot load its buffers"
      : why.find("buffer.uri") != std::string::npos ? why +
        " (an external buffer file is missing, or its size differs from the declared "
        "byteLength)"
                                                    : why;
  }
  warnings.insert(warnings.end(), messages->Warnings.begin(), messages->Warnings.end());
  model = std::move(loaded);
  return std::string();
}
} // namespace gltf
} // namespace armature
