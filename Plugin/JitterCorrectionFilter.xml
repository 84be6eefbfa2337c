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
        Speed (m/s) and Missing (1 where the input pose is missing); field data: NumberOfTwitches, NumberOfJumps, NumberOfCorrectedPoints.
      </Documentation>

      <OutputPort name="Corrected" index="0"/>
      <OutputPort name="Artifacts" index="1"/>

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
          Speed (m/s) above which the movement of a joint between two
          consecutive poses starts an artifact. Must be greater than 0.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="Window"
                            command="SetWindow"
                            number_of_elements="1"
                            default_values="5">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          How far after a fast movement to look for the joint coming back, in the window
          unit: a whole number of poses, or a duration. A window shorter than 2 poses holds
          the previous position instead of interpolating.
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
          Unit of the window: poses, or seconds or milliseconds (then the number of poses
          follows the timestamps, pose by pose, for a variable frame rate).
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
        </EnumerationDomain>
        <Documentation>
          How the poses of an artifact are re-estimated. Default: the straight line between
          the pose before the artifact and the pose that ends it. Linear, Cubic (spline with
          not-a-knot ends), PCHIP (monotone, never overshoots) and Akima: every corrected
          pose is estimated again from all the joint's remaining poses.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="CorrectTwitches"
                         command="SetCorrectTwitches"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Correct twitches (fast movements that come back within the window). When off, a
          twitch is left as it is and labelled "detected" (4).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="CorrectJumps"
                         command="SetCorrectJumps"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Correct jumps (fast movements that do not come back within the window). When off,
          a jump is left as it is and labelled "detected" (4).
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
          Unit of the input coordinates, so that the threshold stays in m/s. Auto takes the
          input's LengthUnit field data (m, cm or mm) when present, metres otherwise.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="TreatZerosAsMissing"
                         command="SetTreatZerosAsMissing"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          Treat a joint at exactly (0, 0, 0) as missing, as some systems write an untracked
          marker. A joint with a NaN coordinate is always missing. Missing poses are left
          as they are and never used to detect or interpolate.
        </Documentation>
      </IntVectorProperty>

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

      <Hints>
        <ShowInMenu category="Temporal" icon=":/JitterCorrection/Icons/JitterCorrection.png"/>
        <PipelineIcon name=":/JitterCorrection/Icons/JitterCorrection.png"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
