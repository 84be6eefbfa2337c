<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="JitterCorrection"
                 class="vtkJitterCorrectionFilter"
                 label="Jitter Correction">
      <Documentation
        short_help="Remove twitches and jumps from joint positions over time."
        long_help="Detects and corrects tracking artifacts in a motion-capture recording.">
        The input is a temporal polydata with one time step per pose and one point per joint.
        A movement faster than the velocity threshold between two poses starts an artifact.
        If the joint comes back within the threshold inside the window, the artifact is a
        twitch (a false detection); otherwise it is a jump (a move that was not tracked).
        Either way the poses in between are re-estimated by interpolation. The whole
        recording is corrected once; scrubbing through time then costs nothing. Output point
        arrays: ArtifactType (0 none, 1 twitch, 2 jump, 3 held, 4 detected but left),
        Speed (m/s) and Missing (1 where the input pose is missing); field data: NumberOfTwitches, NumberOfJumps, NumberOfCorrectedPoints,
        and the recording's metadata with this correction appended to processing_steps, as
        the reference toolbox records it. The Artifacts output lists every event found; the
        Speed Percentiles output gives, per joint, the 50th, 90th, 99th and 99.9th percentile
        and the maximum of the input's speed (m/s), with the number of steps above the
        joint's threshold: real movement sits in the lower percentiles, artifacts at the top.
      </Documentation>

      <OutputPort name="Corrected" index="0"/>
      <OutputPort name="Artifacts" index="1"/>
      <OutputPort name="Speed Percentiles" index="2"/>

      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>
          A temporal polydata: one time step per pose, the same points (joints) at every step.
        </Documentation>
      </InputProperty>

      <DoubleVectorProperty name="VelocityThreshold"
                            label="Velocity Threshold"
                            command="SetVelocityThreshold"
                            number_of_elements="1"
                            default_values="1.0">
        <DoubleRangeDomain name="range" min="0.001" max="20"/>
        <Documentation>
          Speed in m/s above which a joint's move between two consecutive poses starts an artifact (greater than 0).
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="Window"
                            command="SetWindow"
                            number_of_elements="1"
                            default_values="5">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          How far after a fast move to look for the joint coming back, in Window Unit (poses, s or ms; below 2 poses the joint is held).
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="WindowUnit"
                         command="SetWindowUnit"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Poses"/>
          <Entry value="1" text="Seconds"/>
          <Entry value="2" text="Milliseconds"/>
        </EnumerationDomain>
        <Documentation>
          Unit of Window: poses, seconds or milliseconds (a duration becomes a number of poses from the timestamps).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="InterpolationMethod"
                         command="SetInterpolationMethod"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Default"/>
          <Entry value="1" text="Linear"/>
          <Entry value="2" text="Cubic"/>
          <Entry value="3" text="PCHIP"/>
          <Entry value="4" text="Akima"/>
          <Entry value="5" text="Nearest"/>
          <Entry value="6" text="Nearest Up"/>
          <Entry value="7" text="Previous"/>
          <Entry value="8" text="Next"/>
          <Entry value="9" text="Zero"/>
          <Entry value="10" text="SLinear"/>
          <Entry value="11" text="Quadratic"/>
        </EnumerationDomain>
        <Documentation>
          How corrected poses are estimated, in the input's length unit: Default, the straight line across the artifact; the others from all the joint's other poses: Linear, Cubic (not-a-knot spline), PCHIP, Akima, or interp1d's Nearest (a midpoint takes the earlier pose), Nearest Up (the later one), Previous, Next, Zero (the previous pose), SLinear (linear B-spline), Quadratic (quadratic B-spline).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="CorrectTwitches"
                         command="SetCorrectTwitches"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Whether twitches (fast moves that come back within the window) are corrected (on/off); when off they are labelled detected.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="CorrectJumps"
                         command="SetCorrectJumps"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Whether jumps (fast moves that do not come back within the window) are corrected (on/off); when off they are labelled detected.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="LengthUnit"
                         command="SetLengthUnit"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Auto"/>
          <Entry value="1" text="Meters"/>
          <Entry value="2" text="Centimeters"/>
          <Entry value="3" text="Millimeters"/>
        </EnumerationDomain>
        <Documentation>
          Unit of the input coordinates (m, cm or mm; Auto reads the input's LengthUnit field data, else m), so that the threshold stays in m/s.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="TreatZerosAsMissing"
                         command="SetTreatZerosAsMissing"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          Whether a joint at exactly (0, 0, 0) is a missing sample (on/off); a NaN coordinate always is, and missing samples are left as they are.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="KeepInputPositions"
                         command="SetKeepInputPositions"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          Adds the point array InputPosition, the input coordinates, beside the corrected ones: select a joint and use Plot Selection Over Time to see both trajectories.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="ListArtifacts"
                         command="SetListArtifacts"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Whether the second output lists the artifacts, a row each (on/off). Off, the list has its columns and no rows: a very dirty hour has millions of artifacts, and their list takes as long to make as the correction itself.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="SummarizeSpeeds"
                         command="SetSummarizeSpeeds"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Whether the third output sums up each joint's input speeds (percentiles, steps above the threshold) to help choosing thresholds (on/off). Off, the table has its columns and no rows, and no speed is measured.
        </Documentation>
      </IntVectorProperty>

      <StringVectorProperty name="JointInfo"
                            information_only="1">
        <ArraySelectionInformationHelper attribute_name="Joint"/>
      </StringVectorProperty>
      <StringVectorProperty name="JointSelection"
                            label="Joints"
                            command="SetJointArrayStatus"
                            number_of_elements="0"
                            repeat_command="1"
                            number_of_elements_per_command="2"
                            element_types="2 0"
                            information_property="JointInfo">
        <ArraySelectionDomain name="array_list">
          <RequiredProperties>
            <Property name="JointInfo" function="ArrayList"/>
          </RequiredProperties>
        </ArraySelectionDomain>
        <Documentation>
          The joints to correct, all by default. A joint left out passes through unchanged, with ArtifactType 0 and no events, and the totals are those of the joints corrected (the field array CorrectedJoints lists them).
        </Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="JointParameters"
                            label="Joint Parameters"
                            command="AddJointParameters"
                            clean_command="ClearJointParameters"
                            number_of_elements="0"
                            repeat_command="1"
                            number_of_elements_per_command="3"
                            element_types="2 2 2">
        <Documentation>
          A joint's own velocity threshold (m/s) and window (in the window unit), three values per joint: its name, the threshold and the window; an empty value is the filter's own. For example ["HandLeft", "2.5", "", "HandRight", "2.5", ""]. A name that is none of the input's joints, or a value that is not a number or that the filter's own property would refuse, is an error naming the joint.
        </Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="TimestepValues"
                            information_only="1"
                            repeatable="1">
        <TimeStepsInformationHelper/>
        <Documentation>The time steps (poses) of the recording, passed through.</Documentation>
      </DoubleVectorProperty>

      <PropertyGroup label="Detection">
        <Property name="VelocityThreshold"/>
        <Property name="Window"/>
        <Property name="WindowUnit"/>
      </PropertyGroup>
      <PropertyGroup label="Correction">
        <Property name="InterpolationMethod"/>
        <Property name="CorrectTwitches"/>
        <Property name="CorrectJumps"/>
      </PropertyGroup>
      <PropertyGroup label="Data">
        <Property name="LengthUnit"/>
        <Property name="TreatZerosAsMissing"/>
      </PropertyGroup>
      <PropertyGroup label="Joints">
        <Property name="JointSelection"/>
        <Property name="JointParameters"/>
      </PropertyGroup>
      <PropertyGroup label="Output">
        <Property name="KeepInputPositions"/>
        <Property name="ListArtifacts"/>
        <Property name="SummarizeSpeeds"/>
      </PropertyGroup>

      <Hints>
        <!-- The speed percentiles are read when choosing thresholds, not at every run:
             shown on demand (the output's eye), in a spreadsheet or a bar chart. -->
        <View type="None" port="2"/>
        <ShowInMenu category="Temporal" icon=":/JitterCorrection/Icons/JitterCorrection.png"/>
        <PipelineIcon name=":/JitterCorrection/Icons/JitterCorrection.png"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
