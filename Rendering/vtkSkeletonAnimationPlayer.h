// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSkeletonAnimationPlayer
 * @brief   Plays an animated pipeline in a render window: interactively, or frame by frame
 *          into PNG files or a movie.
 *
 * The player drives time the way VTK's pipeline expects it: it sets UPDATE_TIME_STEP on the
 * input of every mapper in the window (actors, 2D actors, volumes, inside assemblies and
 * vtkPropAssembly props such as vtkSkeletonRepresentation) and renders, so each mapper pulls
 * its pipeline (keyframes, IK, skinning, glyphs...) to that time. Nothing in the pipeline has
 * to know about the player.
 *
 * The clip's time comes from TimeSource when set (any algorithm whose first output publishes
 * TIME_STEPS or TIME_RANGE: a skeleton reader, vtkKeyframeAnimation, vtkSkinningFilter...),
 * otherwise from the union of what the mappers' inputs publish (every input port: the skeleton
 * port of vtkSkinnedPolyDataMapper included). Frames are either uniform
 * samples at FrameRate over the time range (FRAME_RATE, the default: what a movie needs) or the
 * published TIME_STEPS themselves (TIME_STEPS: the keys of the clip).
 *
 * Off-screen: WriteFrames() writes one PNG per frame and invokes vtkCommand::ProgressEvent
 * (call data: a double in [0, 1]) after each, WriteMovie() feeds any vtkGenericMovieWriter
 * (vtkOggTheoraWriter in Debian's VTK), WriteImage() saves the current picture.
 * Interactive: Play() advances the time on a repeating timer of the window's interactor, in
 * real time, looping when Loop is on, while the user keeps rotating the view.
 *
 * @code
 * vtkNew<vtkSkeletonAnimationPlayer> player;
 * player->SetRenderWindow(window);
 * player->SetFrameRate(30);
 * if (out) { player->WriteFrames(out, "frame"); } else { player->Play(); interactor->Start(); }
 * @endcode
 */
#ifndef vtkSkeletonAnimationPlayer_h
#define vtkSkeletonAnimationPlayer_h

#include "vtkArmatureRenderingModule.h" // For export macro
#include "vtkObject.h"

#include <memory> // For std::unique_ptr

class vtkAlgorithm;
class vtkGenericMovieWriter;
class vtkProp;
class vtkRenderWindow;
class vtkRenderer;

class VTKARMATURERENDERING_EXPORT vtkSkeletonAnimationPlayer : public vtkObject
{
public:
  static vtkSkeletonAnimationPlayer* New();
  vtkTypeMacro(vtkSkeletonAnimationPlayer, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The window whose props are animated.
   */
  void SetRenderWindow(vtkRenderWindow*);
  vtkGetObjectMacro(RenderWindow, vtkRenderWindow);
  ///@}

  ///@{
  /**
   * Where the clip's TIME_STEPS / TIME_RANGE are read (output port 0). Optional.
   */
  void SetTimeSource(vtkAlgorithm*);
  vtkGetObjectMacro(TimeSource, vtkAlgorithm);
  ///@}

  enum PlayModes
  {
    FRAME_RATE = 0,
    TIME_STEPS = 1
  };

  ///@{
  /**
   * Which frames are shown. Default FRAME_RATE.
   */
  vtkSetClampMacro(PlayMode, int, FRAME_RATE, TIME_STEPS);
  vtkGetMacro(PlayMode, int);
  void SetPlayModeToFrameRate() { this->SetPlayMode(FRAME_RATE); }
  void SetPlayModeToTimeSteps() { this->SetPlayMode(TIME_STEPS); }
  ///@}

  ///@{
  /**
   * Frames per second: the sampling in FRAME_RATE mode, the movie's rate. Default 24.
   */
  vtkSetClampMacro(FrameRate, double, 1e-3, 1e4);
  vtkGetMacro(FrameRate, double);
  ///@}

  ///@{
  /**
   * Play() starts over at the end of the clip. Default on.
   */
  vtkSetMacro(Loop, bool);
  vtkGetMacro(Loop, bool);
  vtkBooleanMacro(Loop, bool);
  ///@}

  /**
   * Reads the time information and computes the frames (done by the methods below as needed).
   * Returns false when nothing in the window publishes a time: there is then one frame, at 0.
   */
  bool UpdateTimeInformation();

  ///@{
  /**
   * The clip's time range, the number of frames and each frame's time (after
   * UpdateTimeInformation, which they call when needed).
   */
  void GetTimeRange(double range[2]);
  int GetNumberOfFrames();
  double GetFrameTime(int frame);
  ///@}

  /**
   * Moves everything in the window to `time` and renders.
   */
  void SetAnimationTime(double time);
  vtkGetMacro(AnimationTime, double);

  /**
   * SetAnimationTime(GetFrameTime(frame)).
   */
  void GoToFrame(int frame);

  /**
   * Sets the requested time on the input of the mapper(s) of `prop` (recursing into
   * assemblies), without rendering. For windows showing several times at once.
   */
  static void SetPropTime(vtkProp* prop, double time);

  /**
   * SetPropTime on every prop of the renderer.
   */
  static void SetRendererTime(vtkRenderer* renderer, double time);

  /**
   * Points the renderer's camera at `bounds` from the front (+z, y up: the way glTF
   * characters face), a little from the right and above, as animation tools open a scene,
   * then zooms by `zoom`.
   */
  static void FrameCharacter(vtkRenderer* renderer, const double bounds[6], double zoom = 0.95);

  /**
   * Writes the window's current picture as PNG. Returns false with an error on failure.
   */
  bool WriteImage(const char* fileName);

  /**
   * Renders every frame and writes `directory`/`prefix`_NNNN.png (the directory is created).
   * Returns the number of frames written, -1 on error.
   */
  int WriteFrames(const char* directory, const char* prefix = "frame");

  /**
   * Renders every frame into the movie writer (its rate set to FrameRate). Returns false on
   * error.
   */
  bool WriteMovie(vtkGenericMovieWriter* writer);

  /**
   * The frame being written by WriteFrames / WriteMovie (for progress reports).
   */
  vtkGetMacro(CurrentFrame, int);

  ///@{
  /**
   * Interactive playback on a repeating timer of the window's interactor (which the caller
   * starts). Stop() removes the timer.
   */
  void Play();
  void Stop();
  bool IsPlaying() const;
  ///@}

protected:
  vtkSkeletonAnimationPlayer();
  ~vtkSkeletonAnimationPlayer() override;

  void OnTimer();

  vtkRenderWindow* RenderWindow = nullptr;
  vtkAlgorithm* TimeSource = nullptr;
  int PlayMode = FRAME_RATE;
  double FrameRate = 24.0;
  bool Loop = true;
  double AnimationTime = 0.0;
  int CurrentFrame = -1;

private:
  vtkSkeletonAnimationPlayer(const vtkSkeletonAnimationPlayer&) = delete;
  void operator=(const vtkSkeletonAnimationPlayer&) = delete;

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
