# kubectl apply -k deploy/k8s   (set the image: kustomize edit set image inkmesh=REGISTRY/inkmesh:TAG)
apiVersion: kustomize.config.k8s.io/v1beta1
kind: Kustomization
resources:
  - configmap.yaml
  - deployment.yaml
  - service.yaml
  - hpa.yaml
  - pdb.yaml
  - redis.yaml
images:
  - name: inkmesh
    newTag: 0.1.0
