#include "vtkAnalyticMetric.h"

#include "MetricAlignArrayNames.h"
#include "metric/AnalyticMetric.h"

#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include <algorithm>

vtkStandardNewMacro(vtkAnalyticMetric);

vtkAnalyticMetric::vtkAnalyticMetric()
{
  this->SetArrayName(metricalign::names::Metric);
}

vtkAnalyticMetric::~vtkAnalyticMetric()
{
  this->SetArrayName(nullptr);
}

int vtkAnalyticMetric::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0], 0);
  vtkDataSet* output = vtkDataSet::GetData(outputVector, 0);
  if (!input || !output)
  {
    vtkErrorMacro("Analytic Metric needs a dataset on its input.");
    return 0;
  }
  output->ShallowCopy(input);
  if (!this->ArrayName || !*this->ArrayName)
  {
    vtkErrorMacro("The output array name is empty.");
    return 0;
  }
  if (this->MetricKind != UNIFORM && !(this->H0 <= this->H))
  {
    vtkWarningMacro("H0 (" << this->H0 << ") is larger than H (" << this->H
                           << "): the layer is coarser than the far field.");
  }

  const auto kind = static_cast<metricalign::AnalyticMetricKind>(this->MetricKind);
  const metricalign::AnalyticMetric metric(kind, this->H0, this->H);

  const vtkIdType numPoints = input->GetNumberOfPoints();
  vtkNew<vtkDoubleArray> tensors;
  tensors->SetName(this->ArrayName);
  tensors->SetNumberOfComponents(6);
  tensors->SetNumberOfTuples(numPoints);
  const char* componentNames[6] = { "XX", "YY", "ZZ", "XY", "YZ", "XZ" };
  for (int c = 0; c < 6; ++c)
  {
    tensors->SetComponentName(c, componentNames[c]);
  }
  double* out = tensors->GetPointer(0);
  const vtkIdType progressStride = std::max<vtkIdType>(numPoints / 20, 10000);
  for (vtkIdType i = 0; i < numPoints; ++i)
  {
    if (i % progressStride == 0)
    {
      this->UpdateProgress(static_cast<double>(i) / std::max<vtkIdType>(numPoints, 1));
      if (this->CheckAbort())
      {
        output->Initialize();
        return 1;
      }
    }
    double p[3];
    input->GetPoint(i, p);
    const metricalign::Metric m = metric.at(metricalign::Vec3(p[0], p[1], p[2]));
    std::copy(m.m.begin(), m.m.end(), out + 6 * i);
  }
  output->GetPointData()->AddArray(tensors);
  output->GetPointData()->SetActiveTensors(this->ArrayName);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkAnalyticMetric::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MetricKind: " << this->MetricKind << "\n";
  os << indent << "H0: " << this->H0 << "\n";
  os << indent << "H: " << this->H << "\n";
  os << indent << "ArrayName: " << (this->ArrayName ? this->ArrayName : "(none)") << "\n";
}
