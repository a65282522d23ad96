<!-- SPDX-License-Identifier: BSD-3-Clause -->
<!-- The render view with vtkSSAO: ParaView's render view (every property, representation
     and behaviour of "RenderView") plus the ambient-occlusion settings of the pass. Defaults
     are the pass's own (vtkSSAORenderPass.h); the plugin's tests compare them with
     AOSettingsTableInfo, read from a newly made pass, and so are the ranges. -->
<ServerManagerConfiguration>
  <ProxyGroup name="views">
    <RenderViewProxy name="SSAORenderView"
                     label="Render View (vtkSSAO)"
                     class="vtkSSAOPVRenderView"
                     base_proxygroup="views"
                     base_proxyname="RenderView">
      <Documentation short_help="Render view with vtkSSAO ambient occlusion">
        ParaView's render view with screen-space ambient occlusion by vtkSSAO, computed after
        the ranks' images are composited, so that it is the same on any number of ranks.
      </Documentation>
      <IntVectorProperty name="AmbientOcclusion" label="Ambient Occlusion"
                         command="SetAmbientOcclusion" number_of_elements="1"
                         default_values="1" panel_visibility="default">
        <BooleanDomain name="bool" />
        <Documentation>Screen-space ambient occlusion on or off.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="AOMethod" label="AO Method" command="SetAOMethod"
                         number_of_elements="1" default_values="1" panel_visibility="default">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Hemisphere kernel" />
          <Entry value="1" text="Horizon (GTAO)" />
          <Entry value="2" text="Visibility bitmask" />
        </EnumerationDomain>
        <Documentation>The occlusion estimator.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="AOAutomaticRadius" label="AO Automatic Radius"
                         command="SetAOAutomaticRadius" number_of_elements="1"
                         default_values="1" panel_visibility="default">
        <BooleanDomain name="bool" />
        <Documentation>The radius is AO Radius Fraction times the diagonal of the bounds of
        all ranks' geometry; off, AO Radius (world units).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="AORadiusFraction" label="AO Radius Fraction"
                            command="SetAORadiusFraction" number_of_elements="1"
                            default_values="0.1" panel_visibility="default">
        <DoubleRangeDomain name="range" min="0.0001" max="1" />
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
          property="AOAutomaticRadius" value="1" /></Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="AORadius" label="AO Radius" command="SetAORadius"
                            number_of_elements="1" default_values="1"
                            panel_visibility="default">
        <DoubleRangeDomain name="range" min="1e-30" max="1e+35" />
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
          property="AOAutomaticRadius" value="0" /></Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="AOIntensity" label="AO Intensity" command="SetAOIntensity"
                            number_of_elements="1" default_values="1"
                            panel_visibility="default">
        <DoubleRangeDomain name="range" min="0" max="10" />
      </DoubleVectorProperty>
      <DoubleVectorProperty name="AOBias" label="AO Bias" command="SetAOBias"
                            number_of_elements="1" default_values="0.025"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="0.5" />
      </DoubleVectorProperty>
      <IntVectorProperty name="AOQuality" label="AO Quality" command="SetAOQuality"
                         number_of_elements="1" default_values="1" panel_visibility="default">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Low" />
          <Entry value="1" text="Medium" />
          <Entry value="2" text="High" />
          <Entry value="3" text="Ultra" />
        </EnumerationDomain>
        <Documentation>Samples and resolution of the estimator (Medium: the most accurate
        within the frame time of ParaView's own ambient occlusion).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="AOBlur" label="AO Blur" command="SetAOBlur"
                         number_of_elements="1" default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool" />
      </IntVectorProperty>
      <!-- deprecated, kept for one release: AOQuality replaces them -->
      <IntVectorProperty name="AOHorizonSlices" label="AO Horizon Slices"
                         command="SetAOHorizonSlices" number_of_elements="1"
                         default_values="2" panel_visibility="never">
        <IntRangeDomain name="range" min="1" max="16" />
        <Documentation>Deprecated: use AO Quality.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="AOHorizonSteps" label="AO Horizon Steps"
                         command="SetAOHorizonSteps" number_of_elements="1"
                         default_values="16" panel_visibility="never">
        <IntRangeDomain name="range" min="1" max="128" />
        <Documentation>Deprecated: use AO Quality.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="AOKernelSize" label="AO Kernel Size"
                         command="SetAOKernelSize" number_of_elements="1"
                         default_values="16" panel_visibility="never">
        <IntRangeDomain name="range" min="1" max="256" />
        <Documentation>Deprecated: use AO Quality.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="AOHalfResolution" label="AO Half Resolution"
                         command="SetAOHalfResolution" number_of_elements="1"
                         default_values="1" panel_visibility="never">
        <BooleanDomain name="bool" />
        <Documentation>Deprecated: use AO Quality.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="AOOutputMode" label="AO Output Mode" command="SetAOOutputMode"
                         number_of_elements="1" default_values="0"
                         panel_visibility="default">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Shaded with AO" />
          <Entry value="1" text="AO only" />
        </EnumerationDomain>
      </IntVectorProperty>
      <IntVectorProperty name="AOPerRank" label="AO Per Rank"
                         command="SetAOPerRank" number_of_elements="1" default_values="0"
                         panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>For comparison only: the AO of each rank's own piece, before
        compositing, with seams along the pieces' boundaries.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="AOSettingsTableInfo" command="GetAOSettingsTable"
                            information_only="1" number_of_elements="39"
                            default_values="0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0">
        <SimpleDoubleInformationHelper />
      </DoubleVectorProperty>
      <PropertyGroup label="Ambient Occlusion (vtkSSAO)">
        <Property name="AmbientOcclusion" />
        <Property name="AOMethod" />
        <Property name="AOAutomaticRadius" />
        <Property name="AORadiusFraction" />
        <Property name="AORadius" />
        <Property name="AOIntensity" />
        <Property name="AOBias" />
        <Property name="AOQuality" />
        <Property name="AOBlur" />
        <Property name="AOOutputMode" />
        <Property name="AOPerRank" />
      </PropertyGroup>
    </RenderViewProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
