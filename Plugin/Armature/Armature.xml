<!--
  Server-manager XML of the Armature ParaView plugin: the readers, animation, IK, retargeting
  and skinning filters of the Armature::Filters module and the bone glyphs and weight colouring
  of Armature::Rendering (the same sources as the VTK build), under the "Armature" menu. Every
  label reads "Armature <What It Is>"; ParaView's Python names drop the spaces.
  Repeatable properties (Joints, RotationKeys) are flat lists, one joint or key per group of
  elements, pushed with a clean command first.
-->
<ServerManagerConfiguration>
  <!-- What CCD and FABRIK share (the goal API of vtkIterativeInverseKinematics): each solver's
       proxy names this one as its base and adds its own properties. -->
  <ProxyGroup name="armature_internal">
    <SourceProxy name="ArmatureIterativeIKBase">
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The skeleton; its pose at the animation time is the starting pose.</Documentation>
      </InputProperty>
      <InputProperty name="TargetInput" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPointSet"/>
        </DataTypeDomain>
        <Hints>
          <Optional/>
        </Hints>
        <Documentation>Optional: a point set whose point TargetPointId is the target (it may
          move over time); without it the target is TargetPosition.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="TargetPosition" command="SetTarget" number_of_elements="3"
                            default_values="0 0 0">
        <Documentation>The target (world space) when TargetInput is not connected.</Documentation>
      </DoubleVectorProperty>
      <IdTypeVectorProperty name="TargetPointId" command="SetTargetPointId"
                            number_of_elements="1" default_values="0">
        <Documentation>Which point of TargetInput is the target.</Documentation>
      </IdTypeVectorProperty>
      <DoubleVectorProperty name="Tolerance" command="SetTolerance" number_of_elements="1"
                            default_values="0.001">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Distance at which a goal counts as reached.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="UseJointLimits" command="SetUseJointLimits"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Honour the skeleton's joint limit arrays.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="Effector" command="SetEffector" number_of_elements="1"
                            default_values="">
        <Documentation>The single goal's effector joint (name).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="Root" command="SetRoot" number_of_elements="1"
                            default_values="">
        <Documentation>The chain's topmost joint (name); empty: ChainLength decides.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="ChainLength" command="SetChainLength" number_of_elements="1"
                         default_values="0">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Joints the chain rotates when Root is empty (0: up to the root).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="UsePole" command="SetUsePole" number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool"/>
      </IntVectorProperty>
      <DoubleVectorProperty name="Pole" command="SetPole" number_of_elements="3"
                            default_values="0 0 0">
        <Documentation>World point the single goal's chain bends toward (with UsePole).</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="Goals" command="AddGoalWithPole" clean_command="RemoveAllGoals"
                            repeat_command="1" number_of_elements_per_command="9"
                            element_types="2 2 1 1 1 0 1 1 1" number_of_elements="0">
        <Documentation>More goals: (effector, chain root or "", target x, y, z, use a pole 0 or
          1, pole x, y, z) each; the pole is the world point the goal's chain bends toward.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="MaximumIterations" command="SetMaximumIterations"
                         number_of_elements="1" default_values="200">
        <IntRangeDomain name="range" min="0"/>
      </IntVectorProperty>
      <DoubleVectorProperty name="MaximumStepAngle" command="SetMaximumStepAngle"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="180"/>
        <Documentation>Damping: degrees a joint turns per iteration at most (0: unlimited).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TimestepValues" information_only="1" repeatable="1">
        <TimeStepsInformationHelper/>
      </DoubleVectorProperty>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="sources">

    <SourceProxy name="ArmatureSkeletonReader" class="vtkSkeletonReader"
                 label="Armature Skeleton Reader">
      <Documentation short_help="Reads an Armature skeleton (.vtp) and plays its stored clip."
                     long_help="Reads a skeleton saved as .vtp in the Armature data contract.">
        The clip stored in the file's field data (chosen by ActiveClip) poses the skeleton at
        the animation time; its key times are the reader's time steps.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
                            animateable="0">
        <FileListDomain name="files"/>
        <Documentation>The skeleton .vtp file.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="ActiveClip" command="SetActiveClip" number_of_elements="1"
                         default_values="0">
        <IntRangeDomain name="range" min="-1"/>
        <Documentation>Index of the stored clip that plays (-1: none, the stored pose).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TimestepValues" information_only="1" repeatable="1">
        <TimeStepsInformationHelper/>
        <Documentation>The clip's key times.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TimeRange" information_only="1">
        <TimeRangeInformationHelper/>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Armature"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="ArmatureBVHReader" class="vtkBVHReader" label="Armature BVH Reader">
      <Documentation short_help="Reads a BVH motion capture take as an animated skeleton."
                     long_help="Reads a Biovision Hierarchy (.bvh) take.">
        One joint per BVH joint and End Site; frame k is at time k * FrameTime. Between frames
        the pose is interpolated (slerp) unless NearestFrame is on.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
                            animateable="0" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The .bvh file.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="Scale" command="SetScale" number_of_elements="1"
                            default_values="1">
        <DoubleRangeDomain name="range" min="1e-12"/>
        <Documentation>Factor on offsets and positions (0.01: centimetres to metres).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="UpAxis" command="SetUpAxis" number_of_elements="1"
                         default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="1" text="Y up (keep)"/>
          <Entry value="2" text="Z up (convert to Y up)"/>
        </EnumerationDomain>
        <Documentation>Which axis is up in the file.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NearestFrame" command="SetNearestFrame" number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Show the nearest frame instead of interpolating between frames.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="StoreClip" command="SetStoreClip" number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Store the take as a clip in the output's field data.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TimestepValues" information_only="1" repeatable="1">
        <TimeStepsInformationHelper/>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TimeRange" information_only="1">
        <TimeRangeInformationHelper/>
      </DoubleVectorProperty>
      <Hints>
        <ReaderFactory extensions="bvh" file_description="Armature BVH Motion Capture"/>
        <ShowInMenu category="Armature"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="ArmatureGLTFCharacterReader" class="vtkGLTFCharacterReader"
                 label="Armature glTF Character Reader">
      <Documentation short_help="Reads a skinned glTF 2.0 character: mesh and skeleton."
                     long_help="Reads a skinned glTF 2.0 character (.gltf, .glb).">
        Output 0 is the bind-pose mesh (one block per primitive, with JOINTS_n / WEIGHTS_n),
        output 1 the skeleton posed by the active clip at the animation time. Connect both to
        Armature Skinning.
      </Documentation>
      <OutputPort name="Mesh" index="0"/>
      <OutputPort name="Skeleton" index="1"/>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
                            animateable="0" panel_visibility="never">
        <FileListDomain name="files"/>
      </StringVectorProperty>
      <IntVectorProperty name="ActiveClip" command="SetActiveClip" number_of_elements="1"
                         default_values="0">
        <IntRangeDomain name="range" min="-1"/>
        <Documentation>Index of the clip that plays (-1: bind pose).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NormalizeWeights" command="SetNormalizeWeights"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
      </IntVectorProperty>
      <DoubleVectorProperty name="TimestepValues" information_only="1" repeatable="1">
        <TimeStepsInformationHelper/>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TimeRange" information_only="1">
        <TimeRangeInformationHelper/>
      </DoubleVectorProperty>
      <Hints>
        <ReaderFactory extensions="gltf glb" file_description="Armature glTF Character"/>
        <ShowInMenu category="Armature"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="ArmatureSkeletonBuilder" class="vtkSkeletonBuilder"
                 label="Armature Skeleton Builder">
      <Documentation short_help="A skeleton from a list of joints."
                     long_help="Builds a skeleton from joints given by name.">
        Joints: one group of five elements per joint, (name, parent name or empty for a root,
        to-parent translation x, y, z), in any order.
      </Documentation>
      <StringVectorProperty name="Joints" command="AddJoint" clean_command="RemoveAllJoints"
                            repeat_command="1" number_of_elements_per_command="5"
                            element_types="2 2 1 1 1" number_of_elements="0">
        <Documentation>(name, parent, tx, ty, tz) per joint; parent "" for a root.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ShowInMenu category="Armature"/>
      </Hints>
    </SourceProxy>

  </ProxyGroup>

  <ProxyGroup name="filters">

    <SourceProxy name="ArmatureKeyframeAnimation" class="vtkKeyframeAnimation"
                 label="Armature Keyframe Animation">
      <Documentation short_help="Poses a skeleton at the animation time from keyframes."
                     long_help="Poses a skeleton from rotation keys, or plays a stored clip.">
        With RotationKeys, this filter's own clip (slerp between keys) poses the skeleton;
        without, the clip number ActiveClip stored in the input plays.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The skeleton.</Documentation>
      </InputProperty>
      <StringVectorProperty name="RotationKeys" command="AddRotationKey"
                            clean_command="RemoveAllChannels" repeat_command="1"
                            number_of_elements_per_command="6" element_types="2 1 1 1 1 1"
                            number_of_elements="0">
        <Documentation>(joint name, time, angle in degrees, axis x, y, z) per key, in
          increasing time per joint.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="ClipName" command="SetClipName" number_of_elements="1"
                            default_values="clip">
        <Documentation>Name of this filter's clip, stored in the output.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="ActiveClip" command="SetActiveClip" number_of_elements="1"
                         default_values="0">
        <IntRangeDomain name="range" min="-1"/>
        <Documentation>Without keys: which clip stored in the input plays (-1: none).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TimestepValues" information_only="1" repeatable="1">
        <TimeStepsInformationHelper/>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Armature"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="ArmatureSkeletonBlend" class="vtkSkeletonBlend"
                 label="Armature Skeleton Blend">
      <Documentation short_help="Blends posed skeletons (animation layers) into one pose."
                     long_help="Normal and additive layers with weights, crossfade keys and masks.">
        One skeleton per layer (select several inputs), all with the same joints. Normal layers
        blend by weight; additive layers add their difference from their own rest pose. A layer's
        weight follows its weight keys (piecewise linear in time) when it has any.
      </Documentation>
      <InputProperty name="Input" command="AddInputConnection" clean_command="RemoveAllInputs"
                     multiple_input="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The layers' skeletons, in layer order.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="LayerWeights" command="SetLayerWeight" repeat_command="1"
                            use_index="1" number_of_elements_per_command="1"
                            number_of_elements="0">
        <Documentation>The constant weight of each layer (default 1), in layer order.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="LayerModes" command="SetLayerMode" repeat_command="1"
                         use_index="1" number_of_elements_per_command="1" number_of_elements="0">
        <Documentation>Per layer: 0 normal (default), 1 additive.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="LayerWeightKeys" command="AddLayerWeightKey"
                            clean_command="RemoveAllLayerWeightKeys" repeat_command="1"
                            number_of_elements_per_command="3" element_types="0 1 1"
                            number_of_elements="0">
        <Documentation>(layer, time, weight) per key: a crossfade.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="LayerMasks" command="SetLayerMask"
                            clean_command="RemoveAllLayerMasks" repeat_command="1"
                            number_of_elements_per_command="4" element_types="0 2 1 0"
                            number_of_elements="0">
        <Documentation>(layer, joint name, value 0..1, include descendants 0/1) per entry.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="TimestepValues" information_only="1" repeatable="1">
        <TimeStepsInformationHelper/>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Armature"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="ArmatureRootMotion" class="vtkRootMotion" label="Armature Root Motion">
      <Documentation short_help="Splits a clip's root motion into a path and an in-place skeleton."
                     long_help="Extracts the root's ground travel (and heading) or applies a path.">
        Extract: output 0 is the skeleton with its clip in place, output 1 the root's ground path
        (a polyline with Time and, with ExtractYaw, Yaw point arrays). Apply: the path on the
        second input moves the clip's root along it.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The skeleton with its clips.</Documentation>
      </InputProperty>
      <InputProperty name="Path" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Hints>
          <Optional/>
        </Hints>
        <Documentation>Apply mode: the path (Time point array, optionally Yaw).</Documentation>
      </InputProperty>
      <IntVectorProperty name="Mode" command="SetMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Extract"/>
          <Entry value="1" text="Apply"/>
        </EnumerationDomain>
      </IntVectorProperty>
      <StringVectorProperty name="RootJoint" command="SetRootJoint" number_of_elements="1"
                            default_values="">
        <Documentation>The travelling joint; empty: the first joint without a parent.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="UpAxis" command="SetUpAxis" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="X"/>
          <Entry value="1" text="Y"/>
          <Entry value="2" text="Z"/>
        </EnumerationDomain>
      </IntVectorProperty>
      <IntVectorProperty name="ExtractYaw" command="SetExtractYaw" number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool"/>
      </IntVectorProperty>
      <IntVectorProperty name="ActiveClip" command="SetActiveClip" number_of_elements="1"
                         default_values="0">
        <IntRangeDomain name="range" min="0"/>
      </IntVectorProperty>
      <OutputPort name="Skeleton" index="0"/>
      <OutputPort name="Path" index="1"/>
      <DoubleVectorProperty name="TimestepValues" information_only="1" repeatable="1">
        <TimeStepsInformationHelper/>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Armature"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="ArmatureForwardKinematics" class="vtkForwardKinematics"
                 label="Armature Forward Kinematics">
      <Documentation short_help="Recomputes a skeleton's world pose from its local pose."/>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
      </InputProperty>
      <Hints>
        <ShowInMenu category="Armature"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="ArmatureSkinning" class="vtkSkinningFilter" label="Armature Skinning">
      <Documentation short_help="Linear blend skinning of a mesh by a skeleton."
                     long_help="Skins a mesh (JOINTS_n / WEIGHTS_n point arrays) by a skeleton.">
        The mesh follows the skeleton's pose at the animation time; the time steps are the
        skeleton's. In parallel each rank skins its piece of the mesh with the whole skeleton.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPointSet"/>
          <DataType value="vtkCompositeDataSet"/>
        </DataTypeDomain>
        <Documentation>The mesh in bind pose.</Documentation>
      </InputProperty>
      <InputProperty name="Skeleton" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The skeleton (Armature data contract).</Documentation>
      </InputProperty>
      <IntVectorProperty name="NormalizeWeights" command="SetNormalizeWeights"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Divide each vertex's blend by its weight sum.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TimestepValues" information_only="1" repeatable="1">
        <TimeStepsInformationHelper/>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Armature"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="ArmatureSkeletonRetarget" class="vtkSkeletonRetarget"
                 label="Armature Skeleton Retarget">
      <Documentation short_help="Poses a character's skeleton from another skeleton's pose."
                     long_help="Retargets a source skeleton's pose (a BVH take) onto a target skeleton (a character), joints mapped by name.">
        Rotations only: each driven target joint gets its source joint's world rotation away
        from the source's rest pose, on the target's own rest orientation; the target keeps its
        bone lengths and InverseBind. Without Mappings, joints with the same name are mapped.
        The time steps are the source's. Connect the output to Armature Skinning's Skeleton.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The target skeleton (e.g. the glTF character reader's Skeleton).</Documentation>
      </InputProperty>
      <InputProperty name="Source" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The source skeleton whose pose drives the target (e.g. a BVH take).</Documentation>
      </InputProperty>
      <StringVectorProperty name="Mappings" command="SetMapping"
                            clean_command="RemoveAllMappings" repeat_command="1"
                            number_of_elements_per_command="2" element_types="2 2"
                            number_of_elements="0">
        <Documentation>(source joint, target joint) per pair; none: joints with the same
          name.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="RootTranslationScale" command="SetRootTranslationScale"
                            number_of_elements="1" default_values="0">
        <Documentation>Factor on the source root's travel applied to the target (0: rotations
          only; 0.01: a centimetre take on a metre character).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="UseSourceRootReference" command="SetUseSourceRootReference"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Measure the root's travel from SourceRootReference instead of the
          source root's rest position.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SourceRootReference" command="SetSourceRootReference"
                            number_of_elements="3" default_values="0 0 0">
        <Documentation>The source root position matching the target's rest (source units),
          e.g. a BVH take's first-frame root position.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SourceToTargetRotation" command="SetSourceToTargetRotation"
                            number_of_elements="4" default_values="0 0 1 0">
        <Documentation>(angle in degrees, axis x, y, z): from the source's world axes to the
          target's, e.g. 180 0 1 0 when the take faces the other way.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="AlignBoneDirections" command="SetAlignBoneDirections"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Correct differing rest postures (a T-pose take on an A-pose character)
          by aligning the rest bone directions first.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="AutomaticMapping" command="SetAutomaticMapping"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Without mappings, find the joint map from the two skeletons (the same
          names, else hips, spine, chest, neck, head and each limb found from the hierarchy and
          the rest positions) instead of pairing equal names only.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TimestepValues" information_only="1" repeatable="1">
        <TimeStepsInformationHelper/>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Armature"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="ArmatureSkeletonGlyphs" class="vtkSkeletonGlyphFilter"
                 label="Armature Skeleton Glyphs">
      <Documentation short_help="Bones as solid glyphs and joints as spheres."
                     long_help="Turns a skeleton into bone glyphs (octahedra or tapered cones) and joint spheres.">
        One glyph per bone from parent to child joint, a leaf bone per leaf joint and a sphere
        per joint, sized relative to the bone lengths. Cell arrays JointId and SkeletonPart
        (0 bone, 1 joint) colour them. Output 1 holds one vertex per joint with JointName, to
        label the joints. The glyphs follow the skeleton's pose at the animation time.
      </Documentation>
      <OutputPort name="Glyphs" index="0"/>
      <OutputPort name="Joints" index="1"/>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The skeleton (Armature data contract).</Documentation>
      </InputProperty>
      <IntVectorProperty name="BoneShape" command="SetBoneShape" number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Octahedral"/>
          <Entry value="1" text="Tapered"/>
        </EnumerationDomain>
      </IntVectorProperty>
      <DoubleVectorProperty name="BoneWidth" command="SetBoneWidth" number_of_elements="1"
                            default_values="0.1">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>The bone's widest radius as a fraction of its length.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="JointRadius" command="SetJointRadius" number_of_elements="1"
                            default_values="0.08">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>The joint sphere's radius as a fraction of the joint's bone.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="GenerateBones" command="SetGenerateBones" number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
      </IntVectorProperty>
      <IntVectorProperty name="GenerateJoints" command="SetGenerateJoints"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
      </IntVectorProperty>
      <IntVectorProperty name="GenerateLeafBones" command="SetGenerateLeafBones"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>A short bone on each leaf joint (hand, head), so its rotation
          shows.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="LeafBoneLength" command="SetLeafBoneLength"
                            number_of_elements="1" default_values="0.5">
        <DoubleRangeDomain name="range" min="0" max="2"/>
        <Documentation>A leaf bone's length as a fraction of its incoming bone.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ThetaResolution" command="SetThetaResolution"
                         number_of_elements="1" default_values="16">
        <IntRangeDomain name="range" min="3" max="128"/>
      </IntVectorProperty>
      <IntVectorProperty name="PhiResolution" command="SetPhiResolution" number_of_elements="1"
                         default_values="12">
        <IntRangeDomain name="range" min="3" max="128"/>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Armature"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="ArmatureSkinWeightColoring" class="vtkSkinWeightColoring"
                 label="Armature Skin Weight Coloring">
      <Documentation short_help="Colours a skinned mesh by one joint's weight or its dominant joint."
                     long_help="Adds a Weight (one joint's weight) or DominantJoint point array and makes it the active scalars.">
        Joint Weight mode: "Weight" in [0, 1], the chosen joint's summed weight at each vertex.
        Dominant Joint mode: "DominantJoint", the joint with the largest weight (-1 where all
        weights are zero). The joint is chosen by JointName (needs the Skeleton) or JointIndex.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet"/>
        </DataTypeDomain>
        <Documentation>The mesh with JOINTS_n / WEIGHTS_n (bind pose or skinned).</Documentation>
      </InputProperty>
      <InputProperty name="Skeleton" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Hints>
          <Optional/>
        </Hints>
        <Documentation>Optional: the skeleton, to choose the joint by name.</Documentation>
      </InputProperty>
      <IntVectorProperty name="Mode" command="SetMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Joint Weight"/>
          <Entry value="1" text="Dominant Joint"/>
        </EnumerationDomain>
      </IntVectorProperty>
      <StringVectorProperty name="JointName" command="SetJointName" number_of_elements="1"
                            default_values="">
        <Documentation>Joint Weight mode: the joint, by name, when JointIndex is -1.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="JointIndex" command="SetJointIndex" number_of_elements="1"
                         default_values="-1">
        <IntRangeDomain name="range" min="-1"/>
        <Documentation>Joint Weight mode: the joint, by index (-1: by JointName).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NormalizeWeights" command="SetNormalizeWeights"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Divide by each vertex's weight sum, as Armature Skinning does.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TimestepValues" information_only="1" repeatable="1">
        <TimeStepsInformationHelper/>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Armature"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="ArmatureTwoBoneIK" class="vtkTwoBoneInverseKinematics"
                 label="Armature Two-Bone IK">
      <Documentation short_help="Analytic two-bone IK: a limb's end joint reaches a target."
                     long_help="Analytic two-bone inverse kinematics (shoulder-elbow-wrist).">
        EndJoint reaches the target exactly when it can; MiddleJoint and UpperJoint default to
        its parent and grandparent. A pole point chooses the bend plane.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The skeleton; its pose at the animation time is the starting pose.</Documentation>
      </InputProperty>
      <InputProperty name="TargetInput" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPointSet"/>
        </DataTypeDomain>
        <Hints>
          <Optional/>
        </Hints>
        <Documentation>Optional: a point set whose point TargetPointId is the target (it may
          move over time); without it the target is TargetPosition.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="TargetPosition" command="SetTarget" number_of_elements="3"
                            default_values="0 0 0">
        <Documentation>The target (world space) when TargetInput is not connected.</Documentation>
      </DoubleVectorProperty>
      <IdTypeVectorProperty name="TargetPointId" command="SetTargetPointId"
                            number_of_elements="1" default_values="0">
        <Documentation>Which point of TargetInput is the target.</Documentation>
      </IdTypeVectorProperty>
      <DoubleVectorProperty name="Tolerance" command="SetTolerance" number_of_elements="1"
                            default_values="0.001">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Distance at which a goal counts as reached.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="UseJointLimits" command="SetUseJointLimits"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Honour the skeleton's joint limit arrays.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="EndJoint" command="SetEndJoint" number_of_elements="1"
                            default_values="">
        <Documentation>The effector (name), e.g. "hand".</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="MiddleJoint" command="SetMiddleJoint" number_of_elements="1"
                            default_values="">
        <Documentation>Empty: the end joint's parent.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="UpperJoint" command="SetUpperJoint" number_of_elements="1"
                            default_values="">
        <Documentation>Empty: the middle joint's parent.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="UsePole" command="SetUsePole" number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool"/>
      </IntVectorProperty>
      <DoubleVectorProperty name="Pole" command="SetPole" number_of_elements="3"
                            default_values="0 0 0">
        <Documentation>World point the middle joint bends toward (with UsePole).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Softness" command="SetSoftness" number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Eases the approach to full extension (0: off).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TimestepValues" information_only="1" repeatable="1">
        <TimeStepsInformationHelper/>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Armature"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="ArmatureAimIK" class="vtkAimInverseKinematics"
                 label="Armature Aim IK">
      <Documentation short_help="Aim IK: a joint's forward axis points at a target."
                     long_help="Turns a joint (or a chain ending at it) to look at a target.">
        AimJoint turns so that its ForwardAxis points at the target exactly; a pole orients its
        UpAxis; ChainLength spreads the turn over ancestors; Weight blends from the input pose.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The skeleton; its pose at the animation time is the starting pose.</Documentation>
      </InputProperty>
      <InputProperty name="TargetInput" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPointSet"/>
        </DataTypeDomain>
        <Hints>
          <Optional/>
        </Hints>
        <Documentation>Optional: a point set whose point TargetPointId is the target (it may
          move over time); without it the target is TargetPosition.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="TargetPosition" command="SetTarget" number_of_elements="3"
                            default_values="0 0 0">
        <Documentation>The target (world space) when TargetInput is not connected.</Documentation>
      </DoubleVectorProperty>
      <IdTypeVectorProperty name="TargetPointId" command="SetTargetPointId"
                            number_of_elements="1" default_values="0">
        <Documentation>Which point of TargetInput is the target.</Documentation>
      </IdTypeVectorProperty>
      <DoubleVectorProperty name="Tolerance" command="SetTolerance" number_of_elements="1"
                            default_values="0.001">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>How far the aim line may miss the target to count as reached.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="UseJointLimits" command="SetUseJointLimits"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Honour the skeleton's joint limit arrays.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="AimJoint" command="SetAimJoint" number_of_elements="1"
                            default_values="">
        <Documentation>The joint that turns (name), e.g. "head".</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="ForwardAxis" command="SetForwardAxis" number_of_elements="3"
                            default_values="0 0 1">
        <Documentation>The axis, in the joint's frame, that points at the target.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="UpAxis" command="SetUpAxis" number_of_elements="3"
                            default_values="0 1 0">
        <Documentation>The axis, in the joint's frame, that the pole orients.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="UsePole" command="SetUsePole" number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool"/>
      </IntVectorProperty>
      <DoubleVectorProperty name="Pole" command="SetPole" number_of_elements="3"
                            default_values="0 0 0">
        <Documentation>World point the up axis turns toward (with UsePole).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Weight" command="SetWeight" number_of_elements="1"
                            default_values="1">
        <DoubleRangeDomain name="range" min="0" max="1"/>
      </DoubleVectorProperty>
      <IntVectorProperty name="ChainLength" command="SetChainLength" number_of_elements="1"
                         default_values="1">
        <IntRangeDomain name="range" min="1"/>
        <Documentation>The joints that share the turn (the aimed joint and its ancestors).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TimestepValues" information_only="1" repeatable="1">
        <TimeStepsInformationHelper/>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Armature"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="ArmatureCCDIK" class="vtkCCDInverseKinematics" label="Armature CCD IK"
                 base_proxygroup="armature_internal" base_proxyname="ArmatureIterativeIKBase">
      <Documentation short_help="Cyclic coordinate descent IK, one or several goals."/>
      <IntVectorProperty name="AnalyticFinish" command="SetAnalyticFinish"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Solve the two joints nearest each effector analytically.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Armature"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="ArmatureFABRIKIK" class="vtkFABRIKInverseKinematics"
                 label="Armature FABRIK IK" base_proxygroup="armature_internal"
                 base_proxyname="ArmatureIterativeIKBase">
      <Documentation short_help="FABRIK IK, one or several goals."/>
      <Hints>
        <ShowInMenu category="Armature"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
  <!-- File > Save Data for a skeleton: the glTF character and BVH writers. Their input is a
       skeleton, which ParaView sees as polydata with 4x4 matrix (16 component) point arrays
       (RestLocal, PoseWorld, InverseBind): ParaView's domains cannot ask for the JointName array
       by name, and the writers refuse, with an error naming it, polydata without one. -->
  <ProxyGroup name="writers">
    <WriterProxy name="ArmatureGLTFCharacterWriter" class="vtkGLTFCharacterWriter"
                 file_name_method="SetFileName" label="Armature glTF Character Writer">
      <Documentation short_help="Writes a skeleton, its clips and optionally its mesh as glTF."
                     long_help="Writes a skeleton (and its skinned mesh) as glTF 2.0 (.gltf, .glb).">
        One node per joint, one skin, every clip of the skeleton as a glTF animation (or only
        the one ClipIndex or ClipName selects); a pose computed upstream (IK, blending,
        retargeting) is baked into one clip from the input's time steps. Mesh: the bind-pose
        mesh (the glTF character reader's Mesh port), optional.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <DataTypeDomain name="input_type" composite_data_supported="0">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <InputArrayDomain name="matrices" attribute_type="point" number_of_components="16"/>
        <Documentation>The skeleton.</Documentation>
      </InputProperty>
      <InputProperty name="Mesh" command="SetMeshConnection" panel_widget="input_selector">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
          <DataType value="vtkMultiBlockDataSet"/>
        </DataTypeDomain>
        <Hints>
          <Optional/>
        </Hints>
        <Documentation>Optional: the skeleton's bind-pose mesh, whose JOINTS_n index its
          joints (e.g. the glTF character reader's Mesh port); "(none)" writes the skeleton and
          its clips only.</Documentation>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1">
        <Documentation>The .gltf or .glb file.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="FileType" command="SetFileType" number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="By extension"/>
          <Entry value="1" text="glTF"/>
          <Entry value="2" text="GLB"/>
        </EnumerationDomain>
        <Documentation>.glb when the name ends in ".glb", else .gltf; or one forced.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="EmbedBuffers" command="SetEmbedBuffers" number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>For .gltf: embed the buffer (base64) or write "name.bin" beside it.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ClipIndex" command="SetClipIndex" number_of_elements="1"
                         default_values="-1">
        <IntRangeDomain name="range" min="-1"/>
        <Documentation>The clip to write (-1: every clip).</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="ClipName" command="SetClipName" number_of_elements="1"
                            default_values="">
        <Documentation>The clip to write by name (empty: ClipIndex decides).</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Bake" command="SetBake" number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="When no clips"/>
          <Entry value="1" text="Always"/>
          <Entry value="2" text="Never"/>
        </EnumerationDomain>
        <Documentation>Bake the input's pose over time into a clip: when the skeleton carries
          no clips, always (a filter that changes the pose passes its input's clips through), or
          never.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SampleRate" command="SetSampleRate" number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Baking: 0 samples the input's time steps, a positive rate its time
          range every 1 / rate seconds.</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="BakedClipName" command="SetBakedClipName"
                            number_of_elements="1" default_values="baked">
        <Documentation>The name of the baked clip.</Documentation>
      </StringVectorProperty>
      <Hints>
        <Property name="Input" show="0"/>
        <Property name="FileName" show="0"/>
        <WriterFactory extensions="gltf glb" file_description="Armature glTF Character"/>
      </Hints>
    </WriterProxy>

    <WriterProxy name="ArmatureBVHWriter" class="vtkBVHWriter" file_name_method="SetFileName"
                 label="Armature BVH Writer">
      <Documentation short_help="Writes a skeleton and one clip as a BVH take."
                     long_help="Writes a skeleton and its motion as Biovision Hierarchy (.bvh).">
        The clip ClipIndex (or ClipName), sampled every FrameTime seconds, or a pose computed
        upstream, sampled over the input's time range. Units as given.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <DataTypeDomain name="input_type" composite_data_supported="0">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <InputArrayDomain name="matrices" attribute_type="point" number_of_components="16"/>
        <Documentation>The skeleton.</Documentation>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1">
        <Documentation>The .bvh file.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="RotationOrder" command="SetRotationOrder" number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Source (the BVH's own, else ZXY)"/>
          <Entry value="1" text="XYZ"/>
          <Entry value="2" text="XZY"/>
          <Entry value="3" text="YXZ"/>
          <Entry value="4" text="YZX"/>
          <Entry value="5" text="ZXY"/>
          <Entry value="6" text="ZYX"/>
        </EnumerationDomain>
        <Documentation>The rotation channels' order.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="FrameTime" command="SetFrameTime" number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Seconds per frame (0: the source BVH's, else the keys' uniform spacing,
          else 1/30 s).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ClipIndex" command="SetClipIndex" number_of_elements="1"
                         default_values="0">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>The clip to write.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="ClipName" command="SetClipName" number_of_elements="1"
                            default_values="">
        <Documentation>The clip to write by name (empty: ClipIndex decides).</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Bake" command="SetBake" number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="When no clips"/>
          <Entry value="1" text="Always"/>
          <Entry value="2" text="Never"/>
        </EnumerationDomain>
        <Documentation>Sample the input's pose over time instead of a clip: when the skeleton
          carries no clips, always, or never.</Documentation>
      </IntVectorProperty>
      <Hints>
        <Property name="Input" show="0"/>
        <Property name="FileName" show="0"/>
        <WriterFactory extensions="bvh" file_description="Armature BVH"/>
      </Hints>
    </WriterProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
