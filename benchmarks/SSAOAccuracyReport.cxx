// SPDX-License-Identifier: BSD-3-Clause
// The accuracy benchmark's report (SSAOAccuracyBenchmark.cxx): the Markdown introduction,
// each scene's table (with its CSV rows), the speed-against-error criteria, the read-out
// check, the progressive refinement's table (with its CSV rows) and the side-by-side image.
// What it writes it also prints, as the measurements come.
#include "SSAOAccuracy.h"

#include "vtkImageAppend.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"

#include <cstdio>

namespace
{
// An AO image (errorMap: an |error| image, white >= 0.5) as gray levels, magenta where not
// covered.
vtkSmartPointer<vtkImageData> GrayImage(
  const std::vector<float>& values, const std::vector<bool>& covered, int w, int h, bool errorMap)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(w, h, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* p = static_cast<unsigned char*>(image->GetScalarPointer());
  for (size_t i = 0; i < values.size(); ++i)
  {
    if (!covered[i])
    {
      p[3 * i] = 255;
      p[3 * i + 1] = 0;
      p[3 * i + 2] = 255;
      continue;
    }
    const float v = errorMap ? std::min(1.f, 2.f * values[i]) : values[i];
    const auto g = static_cast<unsigned char>(std::lround(255.f * std::max(0.f, std::min(1.f, v))));
    p[3 * i] = p[3 * i + 1] = p[3 * i + 2] = g;
  }
  return image;
}
}

namespace SSAOAccuracy
{
void WriteIntroduction(std::ostream& md, const Options& options)
{
  md << "# Speed against error: vtkSSAORenderPass and VTK's vtkSSAOPass\n\n"
     << options.Width << "x" << options.Height << ", median of " << options.Frames
     << " frames after " << options.Warmup
     << " warm-up frames (round-robin, one window per configuration), Mesa llvmpipe. Error of "
        "the AO factor against the ray-traced reference (binary visibility within R, cosine-"
        "weighted, standard error < 0.005 per pixel) with the same radius R = 10 % of the "
        "scene's bounding diagonal, over pixels covered in both and not on a silhouette. The "
        "silhouette-band RMSE is taken over the covered pixels within 3 pixels of a depth "
        "discontinuity or the coverage's edge (where a blur bleeds). vtkSSAORenderPass "
        "configurations use the bilateral denoiser unless marked \"box filter\". The "
        "height-field AO is the same ray-traced AO for the height field of the visible "
        "surface (a ray is occluded where it passes behind a visible point within R): what an "
        "estimator that reads one depth layer as a height field would compute without "
        "sampling error, so its error is that of the height-field assumption.\n";
}

void WriteTable(const Scene& scene, double radius, const References& references,
  const std::vector<Config>& configs, const std::vector<Result>& results, std::ostream& md,
  std::ostream& csv)
{
  md << "\n## " << scene.Name << (scene.Parallel ? " (parallel projection)" : "") << "\n\nRadius "
     << radius << "; reference " << references.Triangles << " triangles, "
     << references.Reference.Rays << " rays.\n\n"
     << "| configuration | median ms/frame | RMSE | mean signed bias | P95 abs error | "
        "silhouette-band RMSE |\n"
     << "|---|---:|---:|---:|---:|---:|\n";
  for (size_t c = 0; c < configs.size(); ++c)
  {
    const Result& r = results[c];
    char row[512];
    std::snprintf(row, sizeof(row), "| %s | %.2f | %.4f | %+.4f | %.4f | %.4f |\n",
      configs[c].Name.c_str(), r.Median, r.RMSE, r.Bias, r.P95, r.BandRMSE);
    md << row;
    csv << scene.Name << ",\"" << configs[c].Name << "\"," << configs[c].Family << ","
        << configs[c].Label() << "," << (configs[c].Blur ? 1 : 0) << "," << r.Median << ","
        << r.RMSE << "," << r.Bias << "," << r.P95 << "," << r.Pixels << "," << r.BandRMSE << "\n";
    std::printf("  %-40s %8.2f ms  RMSE %.4f  bias %+.4f  P95 %.4f  band %.4f\n",
      configs[c].Name.c_str(), r.Median, r.RMSE, r.Bias, r.P95, r.BandRMSE);
  }
  std::fflush(stdout);
}

DefaultSummary WriteCriteria(const std::vector<Config>& configs, const std::vector<Result>& results,
  const Errors& heightField, std::ostream& md)
{
  // The speed-against-error criteria of this scene, from the table above: (1) a
  // configuration of ours more accurate than vtkSSAOPass's most accurate one, in no more
  // time than vtkSSAOPass at its default (kernel 32, no blur); (2) at that time, our lowest
  // error against vtkSSAOPass's default error.
  double bestVtk = 1e30;
  std::string bestVtkName;
  for (size_t c = 0; c < configs.size(); ++c)
  {
    if (configs[c].Family == "vtkSSAOPass" && results[c].RMSE < bestVtk)
    {
      bestVtk = results[c].RMSE;
      bestVtkName = configs[c].Name;
    }
  }
  const double budget = results[VtkDefaultIndex].Median; // vtkSSAOPass kernel 32, blur off
  std::string winners;
  double bestOurs = 1e30;
  std::string bestOursName = "none";
  for (size_t c = 0; c < configs.size(); ++c)
  {
    if (configs[c].Family.rfind("vtkSSAORenderPass", 0) != 0 || results[c].Median > budget)
    {
      continue;
    }
    if (results[c].RMSE < bestVtk)
    {
      winners += (winners.empty() ? "" : "; ") + configs[c].Name;
    }
    if (results[c].RMSE < bestOurs)
    {
      bestOurs = results[c].RMSE;
      bestOursName = configs[c].Name;
    }
  }
  char line[1024];
  std::snprintf(line, sizeof(line),
    "Criteria: vtkSSAOPass's lowest RMSE %.4f (%s); its default time %.2f ms. Ours within "
    "that time and below that RMSE: %s. Our lowest RMSE within that time: %.4f (%s), "
    "%.2f of vtkSSAOPass's default RMSE %.4f.\n",
    bestVtk, bestVtkName.c_str(), budget, winners.empty() ? "none" : winners.c_str(),
    bestOurs < 1e30 ? bestOurs : 0.0, bestOursName.c_str(),
    bestOurs < 1e30 ? bestOurs / results[VtkDefaultIndex].RMSE : 0.0,
    results[VtkDefaultIndex].RMSE);
  md << "\n" << line;
  std::printf("  %s", line);

  // the height-field assumption's own error, beside our most accurate horizon setting
  double bestHorizon = 1e30;
  for (size_t c = 0; c < configs.size(); ++c)
  {
    if (configs[c].Family.rfind("vtkSSAORenderPass horizon", 0) == 0)
    {
      bestHorizon = std::min(bestHorizon, results[c].RMSE);
    }
  }
  std::snprintf(line, sizeof(line),
    "Height-field AO (ray-traced for the height field of the visible surface, no sampling "
    "error): RMSE %.4f, bias %+.4f; half of vtkSSAOPass's default RMSE is %.4f; our most "
    "accurate horizon configuration %.4f.\n",
    heightField.RMSE, heightField.Bias, 0.5 * results[VtkDefaultIndex].RMSE, bestHorizon);
  md << "\n" << line;
  std::printf("  %s", line);

  DefaultSummary summary;
  summary.VtkBestRMSE = bestVtk;
  summary.VtkDefaultRMSE = results[VtkDefaultIndex].RMSE;
  summary.VtkDefaultMs = budget;
  for (size_t c = 0; c < configs.size(); ++c)
  {
    if (configs[c].Default)
    {
      summary.DefaultRMSE = results[c].RMSE;
      summary.DefaultMs = results[c].Median;
      std::snprintf(line, sizeof(line),
        "The default (nothing set): RMSE %.4f in %.2f ms: %s vtkSSAOPass's lowest RMSE, %s its "
        "default time; %.2f of its default RMSE.\n",
        summary.DefaultRMSE, summary.DefaultMs,
        summary.DefaultRMSE < bestVtk ? "below" : "NOT below",
        summary.DefaultMs <= budget ? "within" : "NOT within",
        summary.DefaultRMSE / summary.VtkDefaultRMSE);
      md << "\n" << line;
      std::printf("  %s", line);
    }
  }
  return summary;
}

void WriteDefaultSummary(const std::vector<DefaultSummary>& rows, std::ostream& md)
{
  md << "## The default against vtkSSAOPass\n\n"
     << "vtkSSAORenderPass with nothing set against VTK's vtkSSAOPass in the same run: its most "
        "accurate configuration (lowest RMSE over kernel 16-128, blur on and off) and its "
        "default (kernel 32). Frame times on Mesa llvmpipe (CPU), where every geometry draw "
        "costs about a plain render.\n\n"
     << "| scene | default RMSE | vtkSSAOPass best RMSE | vtkSSAOPass default RMSE | default / "
        "vtkSSAOPass default RMSE | default ms | vtkSSAOPass default ms | below best, in time |\n"
     << "|---|---:|---:|---:|---:|---:|---:|---|\n";
  double ratioSum = 0.0;
  int passed = 0;
  char line[512];
  for (const DefaultSummary& r : rows)
  {
    const bool ok = r.DefaultRMSE < r.VtkBestRMSE && r.DefaultMs <= r.VtkDefaultMs;
    passed += ok ? 1 : 0;
    ratioSum += r.DefaultRMSE / r.VtkDefaultRMSE;
    std::snprintf(line, sizeof(line), "| %s | %.4f | %.4f | %.4f | %.2f | %.2f | %.2f | %s |\n",
      r.Scene.c_str(), r.DefaultRMSE, r.VtkBestRMSE, r.VtkDefaultRMSE,
      r.DefaultRMSE / r.VtkDefaultRMSE, r.DefaultMs, r.VtkDefaultMs, ok ? "yes" : "no");
    md << line;
  }
  const double mean = rows.empty() ? 0.0 : ratioSum / rows.size();
  std::snprintf(line, sizeof(line),
    "\nOn %d of %zu scenes below vtkSSAOPass's lowest RMSE within its default time; mean "
    "RMSE ratio to its default %.2f (criterion: every scene, and at most 0.60).\n\n",
    passed, rows.size(), mean);
  md << line;
  std::printf("%s", line);
}

bool WriteReadOutCheck(const std::vector<Run>& runs, const SSAOReference::Image& ref,
  const std::vector<bool>& interior, std::ostream& md)
{
  // Read-out check. The AO factor of a pass is read as the colour of white actors with
  // ambient 1, diffuse 0, specular 0: plain VTK must then read exactly 1 on every covered
  // pixel, and VTK's pass 1 where the reference finds nothing within the radius.
  const Run& vtk32 = runs[VtkDefaultIndex];
  const size_t n = ref.AO.size();
  long plainCovered = 0;
  long plainNotOne = 0;
  for (size_t i = 0; i < n; ++i)
  {
    if (runs[0].Covered[i])
    {
      ++plainCovered;
      plainNotOne += runs[0].AO[i] != 1.f ? 1 : 0;
    }
  }
  long unoccluded = 0;
  long readsOne = 0;
  for (size_t i = 0; i < n; ++i)
  {
    if (interior[i] && ref.AO[i] == 1.f && vtk32.Covered[i])
    {
      ++unoccluded;
      readsOne += vtk32.AO[i] >= 254.f / 255.f ? 1 : 0;
    }
  }
  char line[512];
  std::snprintf(line, sizeof(line),
    "Read-out check: plain VTK reads 1 on %ld of %ld covered pixels; where the reference "
    "is unoccluded (%ld pixels), vtkSSAOPass kernel 32 reads >= 254/255 on %.1f %%.\n",
    plainCovered - plainNotOne, plainCovered, unoccluded,
    unoccluded ? 100.0 * readsOne / unoccluded : 0.0);
  md << "\n" << line;
  std::printf("  %s", line);
  if (plainNotOne != 0 || plainCovered == 0)
  {
    std::fprintf(stderr, "ERROR: the AO read-out is broken: plain VTK does not read 1\n");
    return false;
  }
  return true;
}

void WriteProgressive(
  const Scene& scene, const std::vector<ProgressiveRow>& rows, std::ostream& md, std::ostream& csv)
{
  // Progressive refinement: the same view rendered again and again, error after k frames.
  md << "\nProgressive refinement (still view, RMSE after k frames):\n\n"
     << "| configuration | 1 | 2 | 4 | 8 | 16 | 32 | 64 | 16 / 1 |\n"
     << "|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const ProgressiveRow& row : rows)
  {
    md << "| " << row.Name;
    double first = 0.0;
    double at16 = 0.0;
    for (size_t m = 0; m < row.Measured.size(); ++m)
    {
      const int k = ProgressiveFrames[m];
      const double rmse = row.Measured[m].RMSE;
      first = k == 1 ? rmse : first;
      at16 = k == 16 ? rmse : at16;
      char cell[64];
      std::snprintf(cell, sizeof(cell), " | %.4f", rmse);
      md << cell;
      csv << scene.Name << ",\"" << row.Name << "\"," << row.RefinementFrames[m] << "," << rmse
          << "," << row.Measured[m].Bias << "\n";
    }
    char ratio[64];
    std::snprintf(ratio, sizeof(ratio), " | %.2f |\n", first > 0.0 ? at16 / first : 0.0);
    md << ratio;
    std::printf(
      "  progressive %-32s RMSE after 1 / 16 frames %.4f / %.4f\n", row.Name.c_str(), first, at16);
  }
}

void WriteImages(const Scene& scene, const std::vector<Config>& configs,
  const std::vector<Run>& runs, const References& references, const Options& options,
  std::ostream& md)
{
  const SSAOReference::Image& ref = references.Reference;
  const SSAOReference::Image& heightField = references.HeightField;
  const Run& vtk32 = runs[VtkDefaultIndex];
  const size_t n = ref.AO.size();
  const int width = options.Width;
  const int height = options.Height;
  // side by side: ours (kernel 16, blur) | VTK's (kernel 32, its default) | reference |
  // |ours - reference|
  size_t oursIndex = 0;
  for (size_t c = 0; c < configs.size(); ++c)
  {
    oursIndex = configs[c].Default ? c : oursIndex;
  }
  const Run& ours = runs[oursIndex];
  std::vector<bool> refCovered(n);
  std::vector<float> error(n);
  for (size_t i = 0; i < n; ++i)
  {
    refCovered[i] = ref.Covered[i] != 0;
    error[i] = std::fabs(ours.AO[i] - ref.AO[i]);
  }
  vtkNew<vtkImageAppend> append;
  append->SetAppendAxis(0);
  append->AddInputData(GrayImage(ours.AO, ours.Covered, width, height, false));
  append->AddInputData(GrayImage(vtk32.AO, vtk32.Covered, width, height, false));
  append->AddInputData(GrayImage(ref.AO, refCovered, width, height, false));
  std::vector<bool> heightFieldCovered(heightField.Covered.begin(), heightField.Covered.end());
  append->AddInputData(GrayImage(heightField.AO, heightFieldCovered, width, height, false));
  append->AddInputData(GrayImage(error, refCovered, width, height, true));
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName((options.Out + "/" + scene.Name + ".png").c_str());
  writer->SetInputConnection(append->GetOutputPort());
  writer->Write();
  md << "\n![" << scene.Name << "](" << scene.Name
     << ".png)\n\nvtkSSAORenderPass default | vtkSSAOPass kernel 32 | reference | "
        "height-field AO | |ours - reference| (white >= 0.5)\n";
}
}
